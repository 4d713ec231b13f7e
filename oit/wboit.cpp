// Weighted blended OIT on the CPU, pass by pass as seed 001 Fig. 3.4 draws it.
//
// The depth pre-pass (seed 001 §3.3) finds each pixel's nearest transparent surface, starting
// from the opaque z-buffer. The seed says only that the pre-pass gives the nearest layer
// "additional weight in the weight function"; oitref evaluates the weight function at the
// fragment's depth behind that nearest surface (view depth z - z_near, window depth
// d - d_near) instead of its depth from the camera, so that the nearest layer always gets the
// largest weight however far from the camera it is: the failure seed 001 Fig. 4.3 shows (far
// smoke given too large a share) is what the pre-pass is for.
#include "wboit.h"

#include "compositing.h"

#include <limits>
#include <stdexcept>

namespace oitref {

namespace {

// What the row kernels read of a triangle to interpolate its view depth.
WboitRowTriangle rowTriangle(const SetupTriangle& t) {
    return {{t.invW[0], t.invW[1], t.invW[2]}, {t.viewDepth[0], t.viewDepth[1], t.viewDepth[2]}};
}

// The pre-pass: nearest transparent surface in front of the opaque one (depth test and write
// on a second z-buffer; colour writes off).
struct NearestTransparentSink {
    TileTargets& targets;
    WeightedTargets& weighted;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        return precedes(key, targets.opaque[i]) && key.depth < weighted.nearestWindow[i];
    }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        weighted.nearestWindow[i] = key.depth;
        weighted.nearestView[i] = f.viewDepth();
        return true;
    }
    // A row of a uniform triangle: both tests, and the nearest's depths, in the row kernel
    // (nearestRow); an opaque row is tested and not kept, as write() does.
    RowCounts writeRow(const UniformSpan& span) {
        const bool keep = !span.shaded.opaque();
        const int passed = nearestRow(weighted.row(targets, span.local + span.lo),
                                      rowFragments(span, glm::vec4(0.0f), false),
                                      rowTriangle(span.triangle), keep);
        return {passed, keep ? passed : 0};
    }
};

// The transparent pass: weighted colour and revealage, depth test against the opaque surface,
// no depth write. The fragments wait in a batch, so that their view depths and weights (a
// division each) are computed in loops over the batch that the compiler vectorizes; they are
// then added to their pixels in the order they arrived, which gives the bits of adding each
// one as it comes (nothing reads the sums before finish()).
// kStored: the targets are of formats narrower than float32 (accum_, reveal_): every blend's
// result is stored converted, fragment by fragment; the row kernels, which keep float32 sums,
// are not offered.
template <bool kRelative, WboitWeight kWeight, bool kStored = false> class AccumulateSink {
public:
    AccumulateSink(TileTargets& targets, WeightedTargets& weighted,
                   ColorFormat accum = ColorFormat::RGBA32F, ColorFormat reveal = ColorFormat::R32F)
        : targets_(targets), weighted_(weighted), accum_(accum), reveal_(reveal) {}

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        return precedesWithoutBranches(key, targets_.opaque[i]);
    }
    bool shades(const Surface& s) const { return !(s.alpha >= 1.0f); }
    template <class F> bool write(int i, const DepthKey& key, const F& f) {
        if (f.opaque()) return false;
        const int n = count_++;
        pixel_[n] = i;
        color_[n] = f.shaded().premultiplied();
        depth_[n] = kRelative ? key.depth - weighted_.nearestWindow[i] : key.depth;
        nearView_[n] = kRelative ? weighted_.nearestView[i] : 0.0f;
        if (f.uniformSurface) {
            // perspectiveWeights' products, the division left for the batch.
            const SetupTriangle& t = f.frame.triangles[f.triangle];
            w0_[n] = (1.0f - f.l1 - f.l2) * t.invW[0];
            w1_[n] = f.l1 * t.invW[1];
            w2_[n] = f.l2 * t.invW[2];
            vd0_[n] = t.viewDepth[0];
            vd1_[n] = t.viewDepth[1];
            vd2_[n] = t.viewDepth[2];
        } else {
            // Already interpolated: weights (1, 0, 0) give it back exactly.
            w0_[n] = 1.0f;
            w1_[n] = w2_[n] = vd1_[n] = vd2_[n] = 0.0f;
            vd0_[n] = f.input.viewDepth;
        }
        if (count_ == kBatch) flush();
        return true;
    }
    // A row of a uniform triangle: tested, weighted and added in the row kernel (wboitRow),
    // after the fragments waiting in the batch, which came first.
    RowCounts writeRow(const UniformSpan& span) requires(!kStored) {
        flush();
        if (span.shaded.opaque()) {
            return {blendRow(RowOp::Count, targets_.row(span.local + span.lo),
                             rowFragments(span, glm::vec4(0.0f), false)),
                    0};
        }
        const int passed = wboitRow(weighted_.row(targets_, span.local + span.lo),
                                    rowFragments(span, span.shaded.premultiplied(), false),
                                    rowTriangle(span.triangle), kWeight, kRelative);
        return {passed, passed};
    }
    // Adds the fragments still waiting; call after the pass.
    void finish() { flush(); }

private:
    static constexpr int kBatch = 64;

    void flush() {
        float weight[kBatch];
        for (int k = 0; k < count_; ++k) {
            const float inv = 1.0f / (w0_[k] + w1_[k] + w2_[k]);
            const float m1 = w1_[k] * inv, m2 = w2_[k] * inv, m0 = 1.0f - m1 - m2;
            const float z = m0 * vd0_[k] + m1 * vd1_[k] + m2 * vd2_[k];
            weight[k] =
                wboit::weight<kWeight>(kRelative ? z - nearView_[k] : z, depth_[k], color_[k].a);
        }
        for (int k = 0; k < count_; ++k) {
            const int i = pixel_[k];
            glm::vec4 accum = weighted_.accum.get(i);
            float& revealage = weighted_.revealage[i];
            compositing::weightedAccumulate(accum, revealage, color_[k], weight[k]);
            if constexpr (kStored) {
                accum = roundTrip(accum_, accum);
                revealage = roundTrip(reveal_, glm::vec4(revealage, 0.0f, 0.0f, 1.0f)).r;
            }
            weighted_.accum.set(i, accum);
            targets_.composited(i);
        }
        count_ = 0;
    }

    TileTargets& targets_;
    WeightedTargets& weighted_;
    ColorFormat accum_, reveal_;
    int count_ = 0;
    int pixel_[kBatch];
    glm::vec4 color_[kBatch];
    float depth_[kBatch], nearView_[kBatch];
    float w0_[kBatch], w1_[kBatch], w2_[kBatch], vd0_[kBatch], vd1_[kBatch], vd2_[kBatch];
};

// Narrower formats take the per-fragment path: the row kernels keep float32 sums.
static_assert(RowSink<AccumulateSink<false, WboitWeight::A>>);
static_assert(!RowSink<AccumulateSink<false, WboitWeight::A, true>>);
static_assert(!RowSink<AccumulateSink<true, WboitWeight::A, true>>);

}  // namespace

void WeightedBlendStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    WeightedTargets& weighted = work.scratch<WeightedTargets>();
    weighted.accum.fill(glm::vec4(0.0f));
    weighted.revealage.fill(1.0f);
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    if (prepass_) {
        weighted.nearestWindow.fill(std::numeric_limits<float>::infinity());
        weighted.nearestView.fill(0.0f);
        NearestTransparentSink nearest{targets, weighted};
        work.rasterize(nearest);
    }
    const bool stored = accumFormat_ != ColorFormat::RGBA32F || revealFormat_ != ColorFormat::R32F;
    const auto accumulate = [&](auto sink) {
        work.rasterize(sink);
        sink.finish();
    };
    wboit::withWeight(weight_, [&](auto w) {
        if (stored && prepass_)
            accumulate(AccumulateSink<true, w.value, true>(targets, weighted, accumFormat_,
                                                           revealFormat_));
        else if (stored)
            accumulate(AccumulateSink<false, w.value, true>(targets, weighted, accumFormat_,
                                                            revealFormat_));
        else if (prepass_)
            accumulate(AccumulateSink<true, w.value>(targets, weighted));
        else
            accumulate(AccumulateSink<false, w.value>(targets, weighted));
    });
    // The resolve (compositing::weightedResolve), in the row kernel over the whole tile.
    wboitResolveRow(weighted.row(targets, 0), targets.color.channel(0), targets.color.channel(1),
                    targets.color.channel(2), targets.color.channel(3), WeightedTargets::kPixels);
    targets.store(work.rect, out);
}

namespace wboit {

std::optional<WboitWeight> parseWeight(std::string_view name) {
    for (int w = 0; w < int(std::size(kWeightNames)); ++w)
        if (kWeightNames[w] == name) return static_cast<WboitWeight>(w);
    return std::nullopt;
}

}  // namespace wboit

}  // namespace oitref
