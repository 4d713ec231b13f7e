// The pass bookkeeping the multi-pass strategies (peel, dual-peel) share.
#pragma once

#include "tile_targets.h"
#include "tolerance.h"

#include "shading/formats.h"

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

// --depth-format, of peel: the format of the peeling passes' depth buffers (shading/formats.h).
// d32f by default, which keeps the pipeline's total order (window depth, draw, primitive): equal
// depths peel one after another. In d24 or d16 the passes compare the stored depths as a GPU's
// depth test and peel test do, LESS and GREATER and nothing else: surfaces whose depths store
// alike are one layer, the first drawn kept and the others lost (z-fighting).
inline constexpr OptionSpec kPeelDepthFormatOption{
    "depth-format",
    "Depth buffer format of peel's passes: d32f (the total depth order), d24 or d16 (depths "
    "compared as stored, the first drawn of equal ones kept)",
    OptionSpec::Kind::Choice,
    "d32f",
    0,
    0,
    kDepthFormatNames};
inline constexpr const OptionSpec* kDepthPeelOptions[] = {&kPeelLayersOption,
                                                          &kPeelDepthFormatOption};

// Exact when every layer is peeled in d32f, approximate with a layer limit or a narrower depth
// format.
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
