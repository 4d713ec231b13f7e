// N premultiplied RGBA colours, one per pixel of a tile, stored as four arrays of channels
// (structure of arrays) rather than as glm::vec4s: the SIMD row kernels (oit/framebuffer_rows.h)
// then blend neighbouring pixels with one vector per channel, at any vector width. Each array
// has limits::kSimdPad lanes past its end, so a kernel may load a whole vector at the last
// pixels; those lanes are never read into a result.
#pragma once

#include "limits.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>

namespace oitref {

template <std::size_t N> class ColorArray {
public:
    // The padding's bytes: scratch a GPU would not need (Strategy::bytesPerPixel leaves it out).
    static constexpr std::size_t kPaddingBytes = 4 * limits::kSimdPad * sizeof(float);

    glm::vec4 get(std::size_t i) const { return {r_[i], g_[i], b_[i], a_[i]}; }
    void set(std::size_t i, const glm::vec4& c) {
        r_[i] = c.r;
        g_[i] = c.g;
        b_[i] = c.b;
        a_[i] = c.a;
    }
    void fill(const glm::vec4& c) {
        r_.fill(c.r);
        g_.fill(c.g);
        b_.fill(c.b);
        a_.fill(c.a);
    }
    // Channel c (0 = r ... 3 = a) of pixels 0 ... N - 1, then the padding.
    float* channel(int c) { return (c == 0 ? r_ : c == 1 ? g_ : c == 2 ? b_ : a_).data(); }
    const float* channel(int c) const {
        return (c == 0 ? r_ : c == 1 ? g_ : c == 2 ? b_ : a_).data();
    }

private:
    std::array<float, N + limits::kSimdPad> r_{}, g_{}, b_{}, a_{};
};

}  // namespace oitref
