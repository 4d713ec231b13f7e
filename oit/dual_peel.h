// `dual-peel`: dual depth peeling (Bavoil & Myers 2008, "Order Independent Transparency with
// Dual Depth Peeling", NVIDIA). A first pass finds each pixel's nearest and farthest
// transparent surface in front of the opaque one; every following pass peels both, the
// nearest composited front to back into a front buffer, the farthest back to front into a
// back buffer, and finds the range for the next pass from the fragments strictly between.
// K layers take ceil(K / 2) + 1 passes instead of K (ceil(K / 2) nearest, floor(K / 2)
// farthest; the last pass of an odd K peels only the near end). Without a layer limit a tile runs
// until its range is empty (exact); the final pixel is front under (back over the opaque surface).
#pragma once

#include "peel.h"

namespace oitref {

struct DualPeelTargets {
    static constexpr int kPixels = TileTargets::kPixels;
    std::array<DepthKey, kPixels> lo, hi;          // this pass's range, inclusive
    std::array<DepthKey, kPixels> nextLo, nextHi;  // the range strictly inside it
    std::array<glm::vec4, kPixels> front, back;    // premultiplied
};

class DualDepthPeelingStrategy : public MultiPassStrategy {
public:
    using MultiPassStrategy::MultiPassStrategy;
    void renderTile(TileWork& work, Image& out) const override;
};

}  // namespace oitref
