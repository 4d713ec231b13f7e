// The accumulation pass and resolves of weighted-sum and weighted-average (weighted_average.h).
#include "weighted_average.h"

#include "compositing.h"

namespace oitref {

namespace {

// Adds each transparent fragment in front of the opaque surface to its pixel's sum and count.
struct SumSink : TransparentFragmentSink<SumSink> {
    std::array<glm::vec4, TileTargets::kPixels>& sum;

    void add(int i, const DepthKey&, const glm::vec4& c) {
        sum[std::size_t(i)] += c;
        targets.composited(i);
    }
};

}  // namespace

void WeightedAverageStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    Sums& sums = work.scratch<Sums>();
    sums.sum.fill(glm::vec4(0.0f));
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    SumSink sink{{targets}, sums.sum};
    work.rasterize(sink);
    for (int i = 0; i < TileTargets::kPixels; ++i) {
        const glm::vec4 behind = targets.color.get(i);
        targets.color.set(i, resolve_ == Resolve::Sum
                                 ? compositing::weightedSum(sums.sum[i], behind)
                                 : compositing::weightedAverage(
                                       sums.sum[i], targets.transparentCount[i], behind));
    }
    targets.store(work.rect, out);
}

}  // namespace oitref
