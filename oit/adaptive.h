// `adaptive`: adaptive transparency (Salvi, Montgomery & Lefohn 2011, "Adaptive Transparency",
// HPG). Two transparent passes after the opaque one. The first builds each pixel's visibility
// function, the transmittance vis(z) = prod (1 - a_j) over the fragments j in front of depth z,
// as a step function of at most N nodes (--adaptive-nodes): a fragment adds a node at its depth
// and scales the nodes behind it by 1 - a; when the nodes overflow, the two neighbours whose
// merge changes the area under the curve least merge, (t_i - t_{i+1}) (z_{i+1} - z_i) over the
// window depth z: node i takes node i + 1's transmittance, which lowers the curve between them,
// so that visibility is kept where it changes most and is never overestimated. The last node
// keeps the total transmittance, so the coverage stays exact. The second pass composites
// every fragment, in any order, with the visibility in front of it:
//   C = sum(c_i a_i vis(z_i)) + vis(behind everything) C_opaque.
// With at most N transparent surfaces in front of a pixel's nearest opaque one no node is
// removed and the result is exact (ToleranceClass::ExactWithinLayers).
//
// Memory per pixel: N nodes of a depth and a transmittance, 8 B each on a GPU (the paper's 4
// to 16 nodes); here N + 1 nodes of a 12 B depth key (the exact order's tie-break) and 4 B,
// plus 16 B of colour sum and 32 B of TileTargets. On a GPU the first pass's read-modify-write
// needs pixel synchronization (the paper's per-pixel lists, or PixelSync); the second is
// additive blending. Here a tile runs on one thread in draw order: deterministic.
#pragma once

#include "tile_targets.h"
#include "tolerance.h"

#include <vector>

namespace oitref {

inline constexpr OptionSpec kAdaptiveNodesOption{
    "adaptive-nodes",
    "Nodes of adaptive's visibility function per pixel (1 ... 32)",
    OptionSpec::Kind::Integer,
    "8",
    1,
    32};
inline constexpr const OptionSpec* kAdaptiveOptions[] = {&kAdaptiveNodesOption};

class AdaptiveStrategy : public TileTargetsStrategy {
public:
    explicit AdaptiveStrategy(const StrategyOptions& options)
        : nodes_(int(options.integer(kAdaptiveNodesOption))) {}
    void renderTile(TileWork& work, Image& out) const override;

    // One tile's visibility functions (N + 1 nodes a pixel, pixel after pixel) and colour sums.
    struct Targets {
        struct Node {
            DepthKey key;
            float transmittance;  // behind this node
        };
        std::vector<Node> nodes;
        std::vector<std::uint8_t> count;
        std::vector<glm::vec4> sum;
        std::size_t heapBytes() const { return vectorBytes(nodes, count, sum); }
    };

private:
    int nodes_;
};

}  // namespace oitref
