// The pass bookkeeping the multi-pass strategies (peel, dual-peel) share.
#pragma once

#include "tile_targets.h"
#include "tolerance.h"

#include <cstdint>
#include <vector>

namespace oitref {

// --peel-layers, of peel and dual-peel: the layers to peel. `peel` runs this many passes,
// `dual-peel` ceil(K / 2) + 1; 0 = until a pass finds no fragment (exact).
inline constexpr OptionSpec kPeelLayersOption{
    "peel-layers",
    "Layers peel and dual-peel peel: the K nearest (K passes) or the ceil(K/2) nearest and "
    "floor(K/2) farthest (ceil(K/2)+1 passes); 0 = until none is left",
    OptionSpec::Kind::Integer,
    "0",
    0,
    1 << 20};
inline constexpr const OptionSpec* kPeelOptions[] = {&kPeelLayersOption};

// Exact when every layer is peeled, approximate with a layer limit.
Guarantee peelingGuarantee(const StrategyOptions& options);

// The frame-wide bookkeeping of the multi-pass strategies: each tile runs its own passes (a
// tile whose last layer is peeled stops, as an occlusion query would tell a GPU for the
// frame); the report gives the passes the frame needed and what a tile needed on average.
class MultiPassStrategy : public TileTargetsStrategy {
public:
    explicit MultiPassStrategy(const StrategyOptions& options)
        : layers_(int(options.integer(kPeelLayersOption))) {}
    void beginFrame(const FrameSettings& settings) override;
    StrategyReport report() const override;

protected:
    // Records that tile `tile` ran `passes` transparent geometry passes, and that the tile's
    // hierarchical depth test culled `culled` triangles over them.
    void countPasses(int tile, int passes, std::uint64_t culled = 0) const {
        passes_[std::size_t(tile)] = passes;
        culled_[std::size_t(tile)] = culled;
    }
    // The triangles culled over the frame's tiles and passes.
    std::uint64_t culledTriangles() const;

    int layers_;  // --peel-layers

private:
    // One per tile, written by the tile's own thread.
    mutable std::vector<int> passes_;
    mutable std::vector<std::uint64_t> culled_;
};

}  // namespace oitref
