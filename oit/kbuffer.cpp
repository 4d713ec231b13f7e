// The k-buffer's transparent pass (sorted insertion of the K nearest, the overflow policies)
// and its front-to-back resolve (kbuffer.h), which MLAB and hybrid transparency share.
#include "kbuffer.h"

#include "compositing.h"

#include <algorithm>
#include <string>

namespace oitref {

namespace {

using Entry = KBufferTargets::Entry;

// The k-buffer pass with overflow policy P: sorted insertion into the pixel's slots, then, when
// they hold K + 1, the policy brings them back to K.
template <KBufferOverflow P> struct KBufferSink : TransparentFragmentSink<KBufferSink<P>> {
    KBufferTargets& kb;
    int k;
    std::uint64_t overflowed = 0;

    void add(int i, const DepthKey& key, const glm::vec4& color) {
        TileTargets& tile = this->targets;
        tile.composited(i);
        Entry* e = &kb.entries[std::size_t(i) * std::size_t(k + 1)];
        int n = kb.count[i];
        int j = n;
        for (; j > 0 && precedes(key, e[j - 1].key); --j) e[j] = e[j - 1];
        e[j] = {key, color};
        if (++n <= k) {
            kb.count[i] = std::uint8_t(n);
            return;
        }
        ++overflowed;
        if constexpr (P == KBufferOverflow::TailBlend)
            tile.color.set(i, compositing::over(e[k].color, tile.color.get(i)));
        if constexpr (P == KBufferOverflow::TailAverage) {
            kb.tailSum[i] += e[k].color;
            ++kb.tailCount[i];
        }
        if constexpr (P == KBufferOverflow::MergeFarthest)
            e[k - 1].color = compositing::under(e[k - 1].color, e[k].color);
        if constexpr (P == KBufferOverflow::MergeNearest) {
            // The neighbours closest in depth (the nearest pair first on a tie).
            int pair = 0;
            for (int m = 1; m < k; ++m)
                if (e[m + 1].key.depth - e[m].key.depth < e[pair + 1].key.depth - e[pair].key.depth)
                    pair = m;
            e[pair].color = compositing::under(e[pair].color, e[pair + 1].color);
            std::copy(e + pair + 2, e + k + 1, e + pair + 1);
        }
    }
};

}  // namespace

std::unique_ptr<Strategy> makeKBuffer(const StrategyOptions& options) {
    const std::string policy = options.choice(kKBufferOverflowOption);
    const auto names = std::begin(kKBufferOverflowNames);
    return std::make_unique<KBufferStrategy>(
        int(options.integer(kKBufferKOption)),
        KBufferOverflow(std::find(names, std::end(kKBufferOverflowNames), policy) - names));
}

void KBufferStrategy::beginFrame(const FrameSettings& settings) {
    TileTargetsStrategy::beginFrame(settings);
    counters_.reset(
        std::size_t(TileGrid::forViewport(settings.width, settings.height).tileCount()));
}

void KBufferStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    KBufferTargets& kb = work.scratch<KBufferTargets>();
    kb.entries.resize(std::size_t(TileTargets::kPixels) * std::size_t(k_ + 1));
    kb.count.assign(TileTargets::kPixels, 0);
    if (overflow_ == KBufferOverflow::TailAverage) {
        kb.tailSum.assign(TileTargets::kPixels, glm::vec4(0.0f));
        kb.tailCount.assign(TileTargets::kPixels, 0);
    } else {
        kb.tailSum.clear();  // left by an earlier hybrid frame: not this frame's memory
        kb.tailCount.clear();
    }
    OpaquePassSink<false> opaque{targets};
    work.rasterize(opaque);
    const auto pass = [&](auto policy) {
        KBufferSink<decltype(policy)::value> sink{{targets}, kb, k_};
        work.rasterize(sink);
        counters_[std::size_t(work.tileIndex)].overflowed = sink.overflowed;
    };
    switch (overflow_) {
    case KBufferOverflow::Drop:
        pass(std::integral_constant<KBufferOverflow, KBufferOverflow::Drop>());
        break;
    case KBufferOverflow::TailBlend:
        pass(std::integral_constant<KBufferOverflow, KBufferOverflow::TailBlend>());
        break;
    case KBufferOverflow::MergeNearest:
        pass(std::integral_constant<KBufferOverflow, KBufferOverflow::MergeNearest>());
        break;
    case KBufferOverflow::MergeFarthest:
        pass(std::integral_constant<KBufferOverflow, KBufferOverflow::MergeFarthest>());
        break;
    case KBufferOverflow::TailAverage:
        pass(std::integral_constant<KBufferOverflow, KBufferOverflow::TailAverage>());
        break;
    }
    std::uint64_t over = 0;
    for (int i = 0; i < TileTargets::kPixels; ++i) {
        const Entry* e = &kb.entries[std::size_t(i) * std::size_t(k_ + 1)];
        glm::vec4 front(0.0f);
        for (int j = 0; j < kb.count[i]; ++j) front = compositing::under(front, e[j].color);
        const glm::vec4 behind =
            overflow_ == KBufferOverflow::TailAverage
                ? compositing::weightedAverage(kb.tailSum[i], kb.tailCount[i], targets.color.get(i))
                : targets.color.get(i);
        targets.color.set(i, compositing::under(front, behind));
        over += targets.transparentCount[i] > std::uint32_t(k_) ? 1 : 0;
    }
    counters_[std::size_t(work.tileIndex)].pixelsOver = over;
    targets.store(work.rect, out);
}

StrategyReport KBufferStrategy::report() const {
    StrategyReport r;
    const KBufferCounters total = counters_.total();
    r.counters = {{"layers_kept", double(k_)}};
    r.append(total);
    const double pixels = double(total.pixelsOver);
    // Dropping loses surfaces from the image, which the user should hear of; the other
    // policies keep every fragment's contribution, approximately, as they were asked to.
    if (pixels > 0 && overflow_ == KBufferOverflow::Drop)
        r.warnings.push_back(std::to_string(std::uint64_t(pixels)) + " pixels held more than the " +
                             std::to_string(k_) +
                             " fragments of the k-buffer; the farthest were dropped "
                             "(--kbuffer-overflow drop): such a pixel is exact only if its "
                             "transparent surfaces in front of the nearest opaque one fit");
    return r;
}

}  // namespace oitref
