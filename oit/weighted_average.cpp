// The accumulation pass and resolves of weighted-sum and weighted-average (weighted_average.h).
#include "weighted_average.h"

namespace oitref {

namespace {

// Adds each transparent fragment in front of the opaque surface to its pixel's sum and count.
struct SumSink {
    TileTargets& targets;
    std::array<glm::vec4, TileTargets::kPixels>& sum;

    bool accepts(Opacity o) const { return o != Opacity::AlwaysOpaque; }
    bool test(int i, const DepthKey& key) const {
        return precedesWithoutBranches(key, targets.opaque[i]);
    }
    template <class F> bool write(int i, const DepthKey&, const F& f) {
        if (f.opaque()) return false;
        sum[i] += f.shaded().premultiplied();
        ++targets.transparentCount[i];
        return true;
    }
    int writeSpan(const UniformSpan& span) {
        if (span.shaded.opaque()) return 0;
        const glm::vec4 c = span.shaded.premultiplied();
        for (int x = span.lo; x <= span.hi; ++x) {
            sum[span.local + x] += c;
            ++targets.transparentCount[span.local + x];
        }
        return span.size();
    }
};

}  // namespace

void WeightedAverageStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::clearedForThisThread(settings_.background);
    Sums& sums = perThreadBuffer<Sums>();
    sums.sum.fill(glm::vec4(0.0f));
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    SumSink sink{targets, sums.sum};
    work.rasterize(sink);
    for (int i = 0; i < TileTargets::kPixels; ++i)
        targets.color[i] = resolve_ == Resolve::Sum
                               ? compositing::weightedSum(sums.sum[i], targets.color[i])
                               : compositing::weightedAverage(
                                     sums.sum[i], targets.transparentCount[i], targets.color[i]);
    targets.store(work.rect, out);
}

}  // namespace oitref
