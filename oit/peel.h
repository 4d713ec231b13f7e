// `peel`: depth peeling (Everitt 2001; seed 002 §2.4.3, Listing 2.1; seed 001 §2.3.2). After the
// opaque pass, every pass rasterizes the transparent triangles again and keeps, per pixel, the
// nearest fragment behind the layer the previous pass peeled: one layer per pass, composited
// front to back. With K passes (--peel-layers) the K nearest layers show; without a limit a
// tile peels until a pass finds no fragment, which is exact (the depth order is total: equal
// depths peel one after another by draw and primitive index). A tile also stops before K
// passes once a pass finds nothing, as an occlusion query would let a GPU stop.
#pragma once

#include "framebuffer_blend.h"

#include <vector>

namespace oitref {

// The frame-wide bookkeeping of the multi-pass strategies: each tile runs its own passes (a
// tile whose last layer is peeled stops, as an occlusion query would tell a GPU for the
// frame); the report gives the passes the frame needed and what a tile needed on average.
class MultiPassStrategy : public TileTargetsStrategy {
public:
    explicit MultiPassStrategy(PeelOptions options) : options_(options) {}
    void beginFrame(const FrameSettings& settings) override;
    StrategyReport report() const override;

protected:
    // Records that tile `tile` ran `passes` transparent geometry passes.
    void countPasses(int tile, int passes) const { passes_[std::size_t(tile)] = passes; }

    PeelOptions options_;

private:
    mutable std::vector<int> passes_;  // one per tile, written by the tile's own thread
};

// One tile's peeling state beside its TileTargets.
struct PeelTargets {
    static constexpr int kPixels = TileTargets::kPixels;
    std::array<DepthKey, kPixels> peeled;   // the layer the last pass kept
    std::array<DepthKey, kPixels> nearest;  // this pass's nearest candidate
    std::array<glm::vec4, kPixels> layer;   // its premultiplied colour
    std::array<glm::vec4, kPixels> front;   // layers so far, composited front to back

    static PeelTargets& forThisThread();
};

class DepthPeelingStrategy : public MultiPassStrategy {
public:
    using MultiPassStrategy::MultiPassStrategy;
    void renderTile(TileWork& work, Image& out) const override;
    std::size_t bufferBytes() const override;
};

}  // namespace oitref
