// `peel`: depth peeling (Everitt 2001; seed 002 §2.4.3, Listing 2.1; seed 001 §2.3.2). After the
// opaque pass, every pass rasterizes the transparent triangles again and keeps, per pixel, the
// nearest fragment behind the layer the previous pass peeled: one layer per pass, composited
// front to back. With K passes (--peel-layers) the K nearest layers show; without a limit a
// tile peels until a pass finds no fragment, which is exact (the depth order is total: equal
// depths peel one after another by draw and primitive index). A tile also stops before K
// passes once a pass finds nothing, as an occlusion query would let a GPU stop.
#pragma once

#include "multi_pass.h"

namespace oitref {

// One tile's peeling state beside its TileTargets.
struct PeelTargets {
    static constexpr int kPixels = TileTargets::kPixels;
    DepthKeyArray<kPixels> peeled;   // the layer the last pass kept
    DepthKeyArray<kPixels> nearest;  // this pass's nearest candidate
    // Its premultiplied colour: layer[i], or, when layerTriangle[i] is not kShaded, the
    // uniform colour (uniformShading) of that triangle, resolved after the pass: a run of a
    // uniform triangle stores 4 bytes per fragment instead of 16.
    static constexpr std::uint32_t kShaded = ~std::uint32_t{0};
    std::array<glm::vec4, kPixels> layer;
    // Padded, like the depth keys, for the row kernel (peelRow).
    std::array<std::uint32_t, kPixels + limits::kSimdPad> layerTriangle;
    std::array<glm::vec4, kPixels> front;  // layers so far, composited front to back
    static constexpr std::size_t kPaddingBytes =
        2 * DepthKeyArray<kPixels>::kPaddingBytes + limits::kSimdPad * sizeof(std::uint32_t);

    // The pass's state from pixel i on, for the row kernel.
    PeelRowTargets row(int i) {
        return {peeled.depths() + i,     peeled.drawIndices() + i,  peeled.primitiveIndices() + i,
                nearest.depths() + i,    nearest.drawIndices() + i, nearest.primitiveIndices() + i,
                layerTriangle.data() + i};
    }
};

class DepthPeelingStrategy : public MultiPassStrategy {
public:
    explicit DepthPeelingStrategy(const StrategyOptions& options)
        : MultiPassStrategy(options),
          depthFormat_(*depthFormatNamed(options.choice(kPeelDepthFormatOption))) {}
    void renderTile(TileWork& work, Image& out) const override;
    // The passes' counters and triangles_tile_culled: the triangles a pass skipped whole in a
    // tile (its hierarchical depth test), summed over the passes and tiles.
    StrategyReport report() const override;

protected:
    std::size_t scratchPadding() const override {
        return TileTargets::kPaddingBytes + PeelTargets::kPaddingBytes;
    }

private:
    DepthFormat depthFormat_;
};

}  // namespace oitref
