// `weighted-sum` (Meshkin 2007) and `weighted-average` (Bavoil & Myers 2008, VTK's default OIT
// pass): after the opaque pass, one transparent pass adds up each pixel's premultiplied colours
// and counts its fragments (commutative: order-independent, no sorting, no per-fragment
// memory); a full-screen resolve (compositing::weightedSum, compositing::weightedAverage) puts
// the result over the opaque surface. Approximate for more than one layer. On a GPU: two
// render targets with additive blending (RGBA16F sum, R16F or R32F count); no atomics.
// Memory per pixel: 32 B of TileTargets + 16 B (the sum); the count is TileTargets'.
#pragma once

#include "tile_targets.h"

namespace oitref {

class WeightedAverageStrategy : public TileTargetsStrategy {
public:
    enum class Resolve { Sum, Average };
    explicit WeightedAverageStrategy(Resolve resolve) : resolve_(resolve) {}
    void renderTile(TileWork& work, Image& out) const override;

private:
    struct Sums {
        std::array<glm::vec4, TileTargets::kPixels> sum;  // premultiplied colours
    };
    Resolve resolve_;
};

}  // namespace oitref
