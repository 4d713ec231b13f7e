// The framebuffer a render produces: premultiplied linear RGBA plus the AOVs every strategy
// writes. Row 0 is the top row.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace oitref {

struct Image {
    int width = 0, height = 0;
    std::vector<glm::vec4> color;  // premultiplied linear RGBA
    std::vector<float> depth;      // window depth of the nearest opaque surface; 1 where none (for
                                   // early-termination strategies: in front of saturation)
    std::vector<std::uint32_t> transparentCount;  // transparent fragments composited in front of it

    Image() = default;
    Image(int w, int h)
        : width(w), height(h), color(std::size_t(w) * h, glm::vec4(0.0f)),
          depth(std::size_t(w) * h, 1.0f), transparentCount(std::size_t(w) * h, 0) {}

    // Makes the image w x h, keeping the allocation (and stale contents) when the size is
    // unchanged: a render overwrites every pixel, and fresh pages cost page faults.
    void resize(int w, int h) {
        if (w == width && h == height) return;
        *this = Image(w, h);
    }

    std::size_t index(int x, int y) const { return std::size_t(y) * width + x; }
    const glm::vec4& at(int x, int y) const { return color[index(x, y)]; }
};

}  // namespace oitref
