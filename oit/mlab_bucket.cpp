// MLAB in depth buckets: the bucketed insertion with MLAB's merge and the front-to-back resolve
// (mlab_bucket.h).
#include "mlab_bucket.h"

#include "compositing.h"

#include <algorithm>

namespace oitref {

namespace {

using Entry = KBufferTargets::Entry;

// Each fragment into its bucket's sorted layers; on overflow the bucket's two farthest merge.
struct BucketSink : TransparentFragmentSink<BucketSink> {
    const MlabBucketStrategy& strategy;
    KBufferTargets& kb;
    int buckets, layers;
    std::uint64_t merged = 0;

    void add(int i, const DepthKey& key, const glm::vec4& color) {
        targets.composited(i);
        const std::size_t bucket =
            std::size_t(i) * std::size_t(buckets) + std::size_t(strategy.bucketOf(key.depth));
        Entry* e = &kb.entries[bucket * std::size_t(layers + 1)];
        int n = kb.count[bucket];
        int j = n;
        for (; j > 0 && precedes(key, e[j - 1].key); --j) e[j] = e[j - 1];
        e[j] = {key, color};
        if (++n > layers) {
            e[layers - 1].color = compositing::under(e[layers - 1].color, e[layers].color);
            n = layers;
            ++merged;
        }
        kb.count[bucket] = std::uint8_t(n);
    }
};

}  // namespace

void MlabBucketStrategy::beginFrame(const FrameSettings& settings) {
    TileTargetsStrategy::beginFrame(settings);
    warp_ = DepthWarp(settings.projection, settings.nearestDistance, settings.farthestDistance);
    counters_.reset(
        std::size_t(TileGrid::forViewport(settings.width, settings.height).tileCount()));
}

int MlabBucketStrategy::bucketOf(float windowDepth) const {
    return std::min(buckets_ - 1, int(warp_(windowDepth) * float(buckets_)));
}

void MlabBucketStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    KBufferTargets& kb = work.scratch<KBufferTargets>();
    const std::size_t buckets = std::size_t(TileTargets::kPixels) * std::size_t(buckets_);
    kb.entries.resize(buckets * std::size_t(layers_ + 1));
    kb.count.assign(buckets, 0);
    kb.tailSum.clear();  // left by an earlier hybrid frame: not this frame's memory
    kb.tailCount.clear();
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    BucketSink sink{{targets}, *this, kb, buckets_, layers_};
    work.rasterize(sink);
    counters_[std::size_t(work.tileIndex)].merged = sink.merged;
    for (std::size_t i = 0; i < std::size_t(TileTargets::kPixels); ++i) {
        glm::vec4 front(0.0f);
        for (std::size_t b = i * std::size_t(buckets_); b < (i + 1) * std::size_t(buckets_); ++b) {
            const Entry* e = &kb.entries[b * std::size_t(layers_ + 1)];
            for (int j = 0; j < kb.count[b]; ++j) front = compositing::under(front, e[j].color);
        }
        targets.color.set(i, compositing::under(front, targets.color.get(i)));
    }
    targets.store(work.rect, out);
}

StrategyReport MlabBucketStrategy::report() const {
    StrategyReport r;
    r.counters = {{"buckets", double(buckets_)}, {"layers_per_bucket", double(layers_)}};
    r.append(counters_.total());
    return r;
}

}  // namespace oitref
