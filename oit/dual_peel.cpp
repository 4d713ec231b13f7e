// Dual depth peeling per tile (Bavoil & Myers 2008): the range pass, then peeling passes that
// take both ends of each pixel's remaining range (dual_peel.h).
#include "dual_peel.h"

#include "compositing.h"

namespace oitref {

namespace {

// The first pass: min and max depth of the transparent fragments in front of the opaque
// surface (the GPU's MAX blending of (-depth, depth) into one two-channel target).
struct RangeSink {
    const TileTargets& targets;
    DualPeelTargets& dual;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const { return precedes(key, targets.opaque[i]); }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        if (precedes(key, dual.nextLo[i])) dual.nextLo[i] = key;
        if (precedes(dual.nextHi[i], key)) dual.nextHi[i] = key;
        return true;
    }
};

// A peeling pass: the fragment at the range's near end goes under the front buffer, the one at
// its far end over the back buffer; those strictly inside give the next range.
struct DualPassSink {
    DualPeelTargets& dual;
    TileTargets& targets;  // its per-fragment AOVs (TileTargets::composited)
    bool peelBack;         // false on the last pass of an odd layer limit: K layers, not K + 1

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        return !precedes(key, dual.lo[i]) && !precedes(dual.hi[i], key);
    }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        if (key == dual.lo[i]) {
            dual.front[i] = compositing::under(dual.front[i], f.shaded().premultiplied());
            targets.composited(i);
        } else if (key == dual.hi[i]) {
            if (!peelBack) return false;
            dual.back[i] = compositing::over(f.shaded().premultiplied(), dual.back[i]);
            targets.composited(i);
        } else {
            if (precedes(key, dual.nextLo[i])) dual.nextLo[i] = key;
            if (precedes(dual.nextHi[i], key)) dual.nextHi[i] = key;
        }
        return true;
    }
};

// Moves the next range into the current one; true when some pixel's range is not empty.
bool advanceRange(DualPeelTargets& dual) {
    bool any = false;
    for (int i = 0; i < DualPeelTargets::kPixels; ++i) {
        dual.lo[i] = dual.nextLo[i];
        dual.hi[i] = dual.nextHi[i];
        dual.nextLo[i] = DepthKey::farthest();
        dual.nextHi[i] = DepthKey::nearest();
        any |= !precedes(dual.hi[i], dual.lo[i]);
    }
    return any;
}

}  // namespace

void DualDepthPeelingStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    DualPeelTargets& dual = work.scratch<DualPeelTargets>();
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    dual.front.fill(glm::vec4(0.0f));
    dual.back.fill(glm::vec4(0.0f));
    dual.nextLo.fill(DepthKey::farthest());
    dual.nextHi.fill(DepthKey::nearest());
    RangeSink range{targets, dual};
    work.rasterize(range);
    int passes = 1;
    const int peelPasses = (layers_ + 1) / 2;
    while (advanceRange(dual) && (layers_ == 0 || passes - 1 < peelPasses)) {
        const bool last = layers_ > 0 && passes == peelPasses;
        DualPassSink sink{dual, targets, !(last && layers_ % 2 == 1)};
        work.rasterize(sink);
        ++passes;
    }
    countPasses(work.tileIndex, passes);
    for (int i = 0; i < DualPeelTargets::kPixels; ++i)
        targets.color.set(
            i, compositing::under(dual.front[i],
                                  compositing::over(dual.back[i], targets.color.get(i))));
    targets.store(work.rect, out);
}

}  // namespace oitref
