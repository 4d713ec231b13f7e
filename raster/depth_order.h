// The total order of surfaces along a pixel (docs/pipeline.md "Conventions" "Order"): nearest
// window depth first, equal depths broken by draw index, then primitive index. Both the
// rasterizer's depth tests and the reference's hit sort use it, so ties resolve the same way on
// both sides.
#pragma once

#include "limits.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>

namespace oitref {

struct DepthKey {
    float depth = std::numeric_limits<float>::infinity();
    std::uint32_t drawIndex = std::numeric_limits<std::uint32_t>::max();
    std::uint32_t primitiveIndex = std::numeric_limits<std::uint32_t>::max();

    // The key of an empty pixel: behind everything.
    static constexpr DepthKey farthest() { return {}; }
    // A key in front of every surface (no surface has it).
    static constexpr DepthKey nearest() { return {-std::numeric_limits<float>::infinity(), 0, 0}; }
    bool operator==(const DepthKey&) const = default;
};

// True when surface a lies in front of surface b.
inline bool precedes(const DepthKey& a, const DepthKey& b) {
    if (a.depth != b.depth) return a.depth < b.depth;
    if (a.drawIndex != b.drawIndex) return a.drawIndex < b.drawIndex;
    return a.primitiveIndex < b.primitiveIndex;
}

// precedes() without branches (& and | of the comparisons; a NaN depth compares false), for
// the depth tests of a row that the rasterizer runs in one loop (tile_rasterizer.h's
// writeRuns): the compiler vectorizes it where precedes() would stay a chain of branches. The
// branches are faster where they are predictable, as in the scalar per-fragment paths.
inline bool precedesWithoutBranches(const DepthKey& a, const DepthKey& b) {
    const bool tie = (a.drawIndex < b.drawIndex) |
                     ((a.drawIndex == b.drawIndex) & (a.primitiveIndex < b.primitiveIndex));
    return (a.depth < b.depth) | ((a.depth == b.depth) & tie);
}

// N depth keys, one per pixel of a tile, stored as three arrays (depths, draw indices,
// primitive indices) rather than as DepthKeys: a row's depth tests then read neighbouring
// pixels with one vector load per field. Indexing reads and assigns whole DepthKeys. Like
// ColorArray, each array has limits::kSimdPad lanes past its end for whole-vector loads.
template <std::size_t N> class DepthKeyArray {
public:
    // The padding's bytes: scratch a GPU would not need (Strategy::bytesPerPixel leaves it out).
    static constexpr std::size_t kPaddingBytes =
        limits::kSimdPad * (sizeof(float) + 2 * sizeof(std::uint32_t));

    class Reference {
    public:
        Reference(DepthKeyArray& keys, std::size_t i) : keys_(keys), i_(i) {}
        Reference& operator=(const DepthKey& k) {
            keys_.depth_[i_] = k.depth;
            keys_.draw_[i_] = k.drawIndex;
            keys_.primitive_[i_] = k.primitiveIndex;
            return *this;
        }
        Reference& operator=(const Reference& r) { return *this = DepthKey(r); }
        operator DepthKey() const { return std::as_const(keys_)[i_]; }

    private:
        DepthKeyArray& keys_;
        std::size_t i_;
    };

    DepthKey operator[](std::size_t i) const { return {depth_[i], draw_[i], primitive_[i]}; }
    Reference operator[](std::size_t i) { return {*this, i}; }
    // Keys i ... i + n - 1 = (depth[0 ... n - 1], drawIndex, primitiveIndex): a run of one
    // triangle's fragments, in loops that vectorize.
    void assign(std::size_t i, std::size_t n, const float* depth, std::uint32_t drawIndex,
                std::uint32_t primitiveIndex) {
        for (std::size_t k = 0; k < n; ++k) depth_[i + k] = depth[k];
        for (std::size_t k = 0; k < n; ++k) draw_[i + k] = drawIndex;
        for (std::size_t k = 0; k < n; ++k) primitive_[i + k] = primitiveIndex;
    }
    void fill(const DepthKey& k) {
        depth_.fill(k.depth);
        draw_.fill(k.drawIndex);
        primitive_.fill(k.primitiveIndex);
    }
    float* depths() { return depth_.data(); }
    std::uint32_t* drawIndices() { return draw_.data(); }
    std::uint32_t* primitiveIndices() { return primitive_.data(); }

private:
    std::array<float, N + limits::kSimdPad> depth_{};
    std::array<std::uint32_t, N + limits::kSimdPad> draw_{}, primitive_{};
};

}  // namespace oitref
