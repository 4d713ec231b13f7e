// Adaptive transparency's visibility-function pass (insertion and compression), its
// compositing pass and resolve (adaptive.h).
#include "adaptive.h"

namespace oitref {

namespace {

using Targets = AdaptiveStrategy::Targets;
using Node = Targets::Node;

// Both transparent passes: kBuild adds each fragment to its pixel's visibility function;
// otherwise each fragment adds its colour times the visibility in front of it.
template <bool kBuild> struct AdaptiveSink : TransparentFragmentSink<AdaptiveSink<kBuild>> {
    Targets& at;
    int nodes;

    void add(int i, const DepthKey& key, const glm::vec4& c) {
        Node* v = &at.nodes[std::size_t(i) * std::size_t(nodes + 1)];
        int n = at.count[i];
        if constexpr (kBuild) {
            int p = n;
            for (; p > 0 && precedes(key, v[p - 1].key); --p) {
                v[p] = v[p - 1];
                v[p].transmittance *= 1.0f - c.a;
            }
            v[p] = {key, (p > 0 ? v[p - 1].transmittance : 1.0f) * (1.0f - c.a)};
            if (++n > nodes) {
                // Merge the neighbours i, i + 1 whose merge changes the area least: node i
                // takes i + 1's transmittance, which lowers the curve over [z_i, z_{i+1}).
                int merge = 0;
                float least = INFINITY;
                for (int k = 0; k + 1 < n; ++k) {
                    const float area = (v[k].transmittance - v[k + 1].transmittance) *
                                       (v[k + 1].key.depth - v[k].key.depth);
                    if (area < least) least = area, merge = k;
                }
                v[merge].transmittance = v[merge + 1].transmittance;
                std::copy(v + merge + 2, v + n, v + merge + 1);
                --n;
            }
            at.count[i] = std::uint8_t(n);
        } else {
            float vis = 1.0f;  // the transmittance of the last node in front of the fragment
            for (int k = 0; k < n && precedes(v[k].key, key); ++k) vis = v[k].transmittance;
            at.sum[std::size_t(i)] += c * vis;
            this->targets.composited(i);
        }
    }
};

}  // namespace

void AdaptiveStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    Targets& at = work.scratch<Targets>();
    const std::size_t pixels = TileTargets::kPixels;
    at.nodes.resize(pixels * std::size_t(nodes_ + 1));
    at.count.assign(pixels, 0);
    at.sum.assign(pixels, glm::vec4(0.0f));
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    AdaptiveSink<true> build{{targets}, at, nodes_};
    work.rasterize(build);
    AdaptiveSink<false> composite{{targets}, at, nodes_};
    work.rasterize(composite);
    for (std::size_t i = 0; i < pixels; ++i) {
        const int n = at.count[i];
        const float t =
            n > 0 ? at.nodes[i * std::size_t(nodes_ + 1) + std::size_t(n - 1)].transmittance : 1.0f;
        targets.color.set(i, at.sum[i] + t * targets.color.get(i));
    }
    targets.store(work.rect, out);
}

}  // namespace oitref
