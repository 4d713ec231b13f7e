// The total order of surfaces along a pixel (DESIGN.md): nearest window depth first, equal
// depths broken by draw index, then primitive index. Both the rasterizer's depth tests and the
// reference's hit sort use it, so ties resolve the same way on both sides.
#pragma once

#include <cstdint>
#include <limits>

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

}  // namespace oitref
