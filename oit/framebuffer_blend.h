// The strategies that blend straight into the tile's framebuffer (tile_targets.h), as
// fixed-function GPU blending does (seed 002 §2.3-2.4): the opaque pass with depth test and
// write, then a transparent pass with depth test against the opaque surfaces, depth write off,
// and a blend operator applied to the tile's colour in draw order (submission order, or the
// sorted order the strategy asks for).
#pragma once

#include "compositing.h"
#include "tile_targets.h"

#include "raster/depth_order.h"

namespace oitref {

// Blends transparent fragments that lie in front of the opaque surface with Blend::apply. With
// kDepthWrite they also write depth, so that later transparent fragments behind them fail the
// test (osgTT's depth-sorted mode, seed 002 §3.2, §4.6.2).
template <class Blend, bool kDepthWrite = false> struct BlendPassSink {
    TileTargets& targets;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        return precedesWithoutBranches(key, targets.opaque[i]);
    }
    bool shades(const Surface& s) const { return !(s.alpha >= 1.0f); }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        targets.color.set(i, Blend::apply(targets.color.get(i), f.shaded()));
        targets.composited(i);
        if constexpr (kDepthWrite) targets.opaque[i] = key;
        return true;
    }
    // Blend::kRowOp is Blend::apply as a row kernel (framebuffer_rows.h), with Blend::rowSource
    // the colour it takes.
    RowCounts writeRow(const UniformSpan& span) {
        const ShadedFragment& f = span.shaded;
        if (f.opaque()) {
            return {blendRow(RowOp::Count, targets.row(span.local + span.lo),
                             rowFragments(span, glm::vec4(0.0f), false)),
                    0};
        }
        const int passed = blendRow(Blend::kRowOp, targets.row(span.local + span.lo),
                                    rowFragments(span, Blend::rowSource(f), kDepthWrite));
        return {passed, passed};
    }
};

// A strategy made of the opaque pass and one blend pass with operator Blend, transparent
// fragments writing depth when kDepthWrite. The stored depth AOV is then that of the nearest
// transparent surface drawn, as the GPU's depth buffer would hold. The order the triangles
// arrive in is the registry row's (StrategyEntry::drawOrder), as a GPU blends in the order the
// application submits.
template <class Blend, bool kDepthWrite = false>
class FramebufferBlendStrategy : public TileTargetsStrategy {
public:
    void renderTile(TileWork& work, Image& out) const override {
        TileTargets& targets = TileTargets::cleared(work, settings_.background);
        OpaquePassSink<false> opaque{targets};
        work.rasterize(opaque);
        BlendPassSink<Blend, kDepthWrite> blend{targets};
        work.rasterize(blend);
        targets.store(work.rect, out);
    }
};

}  // namespace oitref
