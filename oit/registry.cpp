// The strategy registry: the one table of ids, summaries, seed sections and factories.
#include "registry.h"

#include "abuffer_strategy.h"
#include "additive_blend.h"
#include "blend_unsorted.h"
#include "multiplicative_blend.h"
#include "opaque.h"

#include <array>

namespace oitref {

namespace {

template <class S> std::unique_ptr<Strategy> make(const StrategyOptions&) {
    return std::make_unique<S>();
}

constexpr std::array kStrategies = {
    StrategyEntry{"opaque", "z-buffer only, alpha ignored (exact for opaque scenes)",
                  "002 §4 \"None\"", ToleranceClass::Exact, true, &make<OpaqueStrategy>},
    StrategyEntry{"blend-unsorted",
                  "over blending in submission order (exact only if drawn back to front)",
                  "002 §2.3, §3.2 \"delayed blend\"", ToleranceClass::Approximate, false,
                  &make<BlendUnsortedStrategy>},
    StrategyEntry{"additive",
                  "colour += fragment colour, saturating (approximate, order-independent)",
                  "002 §2.4.1", ToleranceClass::Approximate, false, &make<AdditiveBlendStrategy>},
    StrategyEntry{"multiplicative", "colour *= fragment colour (approximate, order-independent)",
                  "002 §2.4.2", ToleranceClass::Approximate, false,
                  &make<MultiplicativeBlendStrategy>},
    StrategyEntry{"ppll-postsort",
                  "linked lists, insertion sort of up to 16/32/64 fragments at resolve (exact "
                  "within the array)",
                  "000 §5 PostSort, 001 §3.4", ToleranceClass::Exact, false,
                  &makeABufferStrategy<kPpllPostSort>},
    StrategyEntry{
        "ppll-postmerge16", "linked lists, chunks of 16 sorted and merged at resolve (exact)",
        "000 §5 PostMerge16", ToleranceClass::Exact, false, &makeABufferStrategy<kPpllPostMerge16>},
    StrategyEntry{"presort-lf", "lock-free insertion sort on 64-bit CAS (exact)",
                  "000 §4.2, §5 PreSortLF", ToleranceClass::Exact, false,
                  &makeABufferStrategy<kPresortLf>},
    StrategyEntry{"presort-lf*",
                  "presort-lf with early termination at the saturation threshold (bounded error)",
                  "000 §4.2 Fig. 6, §5 PreSortLF*", ToleranceClass::Approximate, false,
                  &makeABufferStrategy<kPresortLfEarly>},
    StrategyEntry{"presort-lf-merge2", "two lock-free sorted lists per pixel, merged (exact)",
                  "000 §5 PreSortLFMerge2", ToleranceClass::Exact, false,
                  &makeABufferStrategy<kPresortLfMerge2>},
    StrategyEntry{"presort-lf-merge2*", "presort-lf-merge2 with early termination (bounded error)",
                  "000 §5 PreSortLFMerge2*", ToleranceClass::Approximate, false,
                  &makeABufferStrategy<kPresortLfMerge2Early>},
    StrategyEntry{"presort-lf-bp",
                  "presort-lf with a back pointer to the last record: O(1) insertion front to "
                  "back (exact)",
                  "000 §6 (future work: back-pointer semantics)", ToleranceClass::Exact, false,
                  &makeABufferStrategy<kPresortLfBp>},
    StrategyEntry{"presort-cs", "insertion sort under a per-pixel spin lock (exact)",
                  "000 §5 PreSortCS", ToleranceClass::Exact, false,
                  &makeABufferStrategy<kPresortCs>},
    StrategyEntry{"presort-cs*", "presort-cs with early termination (bounded error)",
                  "000 §5 PreSortCS*", ToleranceClass::Approximate, false,
                  &makeABufferStrategy<kPresortCsEarly>},
};

}  // namespace

std::span<const StrategyEntry> strategyRegistry() {
    return kStrategies;
}

const StrategyEntry* findStrategy(std::string_view id) {
    for (const StrategyEntry& e : kStrategies)
        if (e.id == id) return &e;
    return nullptr;
}

std::string strategyFileStem(std::string_view id) {
    std::string stem;
    for (const char c : id) stem += c == '*' ? std::string("-star") : std::string(1, c);
    return stem;
}

}  // namespace oitref
