// Depth peeling per tile (Everitt 2001; seed 002 Listing 2.1): the opaque pass, then one pass
// per layer with the two depth tests (peel.h).
#include "peel.h"

#include <algorithm>

namespace oitref {

namespace {

// One peeling pass: the nearest transparent fragment behind the peeled layer and in front of
// the opaque surface (the two depth tests of Listing 2.1).
struct PeelPassSink {
    PeelTargets& peel;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        // Both tests, without a branch between them: the row loop stays straight-line code.
        return (int(precedesWithoutBranches(peel.peeled[i], key)) &
                int(precedesWithoutBranches(key, peel.nearest[i]))) != 0;
    }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        peel.nearest[i] = key;
        peel.layer[i] = f.shaded().premultiplied();
        peel.layerTriangle[i] = PeelTargets::kShaded;
        return true;
    }
    // The two tests and the candidate's key and triangle in the row kernel (peelRow).
    RowCounts writeRow(const UniformSpan& span) {
        const bool keep = !span.shaded.opaque();
        const int passed = peelRow(peel.row(span.local + span.lo),
                                   rowFragments(span, glm::vec4(0.0f), true), span.index, keep);
        return {passed, keep ? passed : 0};
    }
};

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

void DepthPeelingStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    PeelTargets& peel = work.scratch<PeelTargets>();
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    peel.peeled.fill(DepthKey::nearest());
    peel.front.fill(glm::vec4(0.0f));
    int passes = 0;
    for (bool found = true; found && (layers_ == 0 || passes < layers_);) {
        peel.nearest = targets.opaque;
        PeelPassSink sink{peel};
        work.rasterize(sink);
        ++passes;
        found = false;
        LayerColor layerColor(*work.frame);
        for (int i = 0; i < PeelTargets::kPixels; ++i) {
            if (!precedes(peel.nearest[i], targets.opaque[i])) continue;  // nothing left here
            peel.front[i] = compositing::under(peel.front[i], layerColor(peel, i));
            peel.peeled[i] = peel.nearest[i];
            ++targets.transparentCount[i];
            found = true;
        }
    }
    countPasses(work.tileIndex, passes);
    for (int i = 0; i < PeelTargets::kPixels; ++i)
        targets.color.set(i, compositing::under(peel.front[i], targets.color.get(i)));
    targets.store(work.rect, out);
}

}  // namespace oitref
