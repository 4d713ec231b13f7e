// The pass bookkeeping the multi-pass strategies (peel, dual-peel) share.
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

}  // namespace oitref
