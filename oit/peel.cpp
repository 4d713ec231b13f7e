// Depth peeling per tile (Everitt 2001; seed 002 Listing 2.1): the opaque pass, then one pass
// per layer with the two depth tests (peel.h).
#include "peel.h"

#include "compositing.h"

#include "raster/row_plane.h"

#include <algorithm>

namespace oitref {

namespace {

// A key as a depth buffer of `format` holds it: the depth stored and nothing to break ties,
// so that precedes() is the depth test's LESS on stored depths (--depth-format).
DepthKey storedKey(DepthFormat format, const DepthKey& key) {
    return {roundTrip(format, key.depth), 0, 0};
}

// One peeling pass: the nearest transparent fragment behind the peeled layer and in front of
// the opaque surface (the two depth tests of Listing 2.1). kStored: the keys are storedKey()s
// of `format`, tested fragment by fragment (the row kernel and the hierarchical test work on
// the total order).
template <bool kStored> struct PeelPassSink {
    PeelTargets& peel;
    // The nearest layer the pass before peeled at a pixel where it found one (-inf before the
    // first pass): the other pixels have nothing left to peel, no fragment is kept there.
    float peeledMin;
    std::uint64_t culled = 0;  // triangles culled()
    DepthFormat format = DepthFormat::D32F;

    DepthKey key(const DepthKey& k) const { return kStored ? storedKey(format, k) : k; }
    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    // The tile's hierarchical depth test: a triangle whose every vertex lies in front of
    // peeledMin has all its fragments in front of every pixel's peeled layer (its depths
    // interpolate its vertices' within kPlaneDepthSlack), so none passes the first test.
    bool culls(const SetupTriangle& t) requires(!kStored) {
        const auto inFront = [&](float z) { return z + kPlaneDepthSlack < peeledMin; };
        const bool all =
            inFront(t.windowDepth[0]) && inFront(t.windowDepth[1]) && inFront(t.windowDepth[2]);
        culled += all ? 1 : 0;
        return all;
    }
    bool test(int i, const DepthKey& fragment) const {
        const DepthKey k = key(fragment);
        // Both tests, without a branch between them: the row loop stays straight-line code.
        return (int(precedesWithoutBranches(peel.peeled[i], k)) &
                int(precedesWithoutBranches(k, peel.nearest[i]))) != 0;
    }
    bool shades(const Surface& s) const { return !(s.alpha >= 1.0f); }
    template <class F> bool write(int i, const DepthKey& fragment, const F& f) {
        if (f.opaque()) return false;
        peel.nearest[i] = key(fragment);
        peel.layer[i] = f.shaded().premultiplied();
        peel.layerTriangle[i] = PeelTargets::kShaded;
        return true;
    }
    // The two tests and the candidate's key and triangle in the row kernel (peelRow).
    RowCounts writeRow(const UniformSpan& span) requires(!kStored) {
        const bool keep = !span.shaded.opaque();
        const int passed = peelRow(peel.row(span.local + span.lo),
                                   rowFragments(span, glm::vec4(0.0f), true), span.index, keep);
        return {passed, keep ? passed : 0};
    }
};

// Stored depths are tested fragment by fragment: the row kernel and the hierarchical test work
// on the total order.
static_assert(RowSink<PeelPassSink<false>> && CullingSink<PeelPassSink<false>>);
static_assert(!RowSink<PeelPassSink<true>> && !CullingSink<PeelPassSink<true>>);

// The colour of the layer a pass kept at pixel i.
class LayerColor {
public:
    explicit LayerColor(const FrameGeometry& frame) : frame_(frame) {}
    glm::vec4 operator()(const PeelTargets& peel, int i) {
        const std::uint32_t t = peel.layerTriangle[i];
        if (t == PeelTargets::kShaded) return peel.layer[i];
        if (t != triangle_) {  // neighbouring pixels mostly share their triangle
            triangle_ = t;
            const SetupTriangle& setup = frame_.triangles[t];
            color_ = std::visit(
                [&](const auto& m) { return uniformShading(m, setup, frame_).premultiplied(); },
                frame_.materials[setup.materialIndex]);
        }
        return color_;
    }

private:
    const FrameGeometry& frame_;
    std::uint32_t triangle_ = PeelTargets::kShaded;
    glm::vec4 color_{0.0f};
};

}  // namespace

StrategyReport DepthPeelingStrategy::report() const {
    StrategyReport r = MultiPassStrategy::report();
    r.counters.emplace_back("triangles_tile_culled", double(culledTriangles()));
    return r;
}

void DepthPeelingStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    PeelTargets& peel = work.scratch<PeelTargets>();
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    peel.peeled.fill(DepthKey::nearest());
    peel.front.fill(glm::vec4(0.0f));
    int passes = 0;
    std::uint64_t culled = 0;
    float peeledMin = DepthKey::nearest().depth;
    const bool stored = depthFormat_ != DepthFormat::D32F;
    // The opaque surface as the passes' depth buffers hold it.
    const auto opaqueKey = [&](int i) {
        return stored ? storedKey(depthFormat_, targets.opaque[i]) : DepthKey(targets.opaque[i]);
    };
    for (bool found = true; found && (layers_ == 0 || passes < layers_);) {
        if (stored) {
            for (int i = 0; i < PeelTargets::kPixels; ++i) peel.nearest[i] = opaqueKey(i);
            PeelPassSink<true> sink{peel, peeledMin, 0, depthFormat_};
            work.rasterize(sink);
        } else {
            peel.nearest = targets.opaque;
            PeelPassSink<false> sink{peel, peeledMin};
            work.rasterize(sink);
            culled += sink.culled;
        }
        ++passes;
        found = false;
        peeledMin = DepthKey::farthest().depth;
        LayerColor layerColor(*work.frame);
        for (int i = 0; i < PeelTargets::kPixels; ++i) {
            if (!precedes(peel.nearest[i], opaqueKey(i))) continue;  // nothing left here
            peel.front[i] = compositing::under(peel.front[i], layerColor(peel, i));
            peel.peeled[i] = peel.nearest[i];
            peeledMin = std::min(peeledMin, peel.nearest.depths()[i]);
            targets.composited(i);
            found = true;
        }
    }
    countPasses(work.tileIndex, passes, culled);
    for (int i = 0; i < PeelTargets::kPixels; ++i)
        targets.color.set(i, compositing::under(peel.front[i], targets.color.get(i)));
    targets.store(work.rect, out);
}

}  // namespace oitref
