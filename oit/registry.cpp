// The strategy registry: the one table of ids, summaries, seed sections and factories.
#include "registry.h"

#include "abuffer_strategy.h"
#include "additive_blend.h"
#include "blend_unsorted.h"
#include "dual_peel.h"
#include "multiplicative_blend.h"
#include "opaque.h"
#include "peel.h"
#include "sorted_blend.h"
#include "wboit.h"

#include <array>

namespace oitref {

namespace {

template <class S> std::unique_ptr<Strategy> make(const StrategyOptions&) {
    return std::make_unique<S>();
}

template <bool kPrepass> std::unique_ptr<Strategy> makeWboit(const StrategyOptions& o) {
    return std::make_unique<WeightedBlendStrategy>(o.wboit, kPrepass);
}

template <class S> std::unique_ptr<Strategy> makePeeling(const StrategyOptions& o) {
    return std::make_unique<S>(o.peel);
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
    StrategyEntry{"sorted-object",
                  "draws sorted by bounding-box centre, over blending back to front, depth write "
                  "off (exact only where objects separate in depth)",
                  "001 §2.3.1", ToleranceClass::Approximate, false, &make<SortedObjectStrategy>},
    StrategyEntry{"sorted-object-zwrite",
                  "sorted-object with depth test and write on: surfaces behind a nearer one "
                  "drawn earlier are lost",
                  "002 §3.2 \"depth sorted\", §4.6.2, §4.8", ToleranceClass::Approximate, false,
                  &make<SortedObjectDepthWriteStrategy>},
    StrategyEntry{"sorted-triangle",
                  "every triangle sorted by its centroid, over blending back to front (the "
                  "painter's algorithm; wrong where triangles intersect or overlap cyclically)",
                  "000 §2.3", ToleranceClass::Approximate, false, &make<SortedTriangleStrategy>},
    StrategyEntry{"wboit",
                  "weighted blended OIT: weighted average colour, exact coverage (--wboit-weight)",
                  "001 §2.3.4, §3.3; McGuire & Bavoil 2013", ToleranceClass::Approximate, false,
                  &makeWboit<false>},
    StrategyEntry{"wboit-prepass",
                  "wboit weighting each fragment by its depth behind the pixel's nearest "
                  "transparent surface (depth pre-pass)",
                  "001 §3.3 (pre-pass variant)", ToleranceClass::Approximate, false,
                  &makeWboit<true>},
    StrategyEntry{"peel",
                  "depth peeling, one layer per pass until none is left, or --peel-layers K "
                  "passes (exact when every layer is peeled)",
                  "002 §2.4.3, Listing 2.1; 001 §2.3.2", ToleranceClass::Exact, false,
                  &makePeeling<DepthPeelingStrategy>, true},
    StrategyEntry{"dual-peel",
                  "dual depth peeling, nearest and farthest layer per pass: ceil(K/2)+1 passes "
                  "(exact when every layer is peeled)",
                  "Bavoil & Myers 2008", ToleranceClass::Exact, false,
                  &makePeeling<DualDepthPeelingStrategy>, true},
    StrategyEntry{"ppll-postsort",
                  "linked lists, insertion sort of up to 16/32/64 fragments at resolve (exact "
                  "within the array)",
                  "000 §5 PostSort, 001 §3.4", ToleranceClass::ExactWithinLayers, false,
                  &makeABufferStrategy<kPpllPostSort>},
    StrategyEntry{
        "ppll-postmerge16", "linked lists, chunks of 16 sorted and merged at resolve (exact)",
        "000 §5 PostMerge16", ToleranceClass::Exact, false, &makeABufferStrategy<kPpllPostMerge16>},
    StrategyEntry{"presort-lf", "lock-free insertion sort on 64-bit CAS (exact)",
                  "000 §4.2, §5 PreSortLF", ToleranceClass::Exact, false,
                  &makeABufferStrategy<kPresortLf>},
    StrategyEntry{"presort-lf*",
                  "presort-lf with early termination at the saturation threshold (bounded error)",
                  "000 §4.2 Fig. 6, §5 PreSortLF*", ToleranceClass::Bounded, false,
                  &makeABufferStrategy<kPresortLfEarly>},
    StrategyEntry{"presort-lf-merge2", "two lock-free sorted lists per pixel, merged (exact)",
                  "000 §5 PreSortLFMerge2", ToleranceClass::Exact, false,
                  &makeABufferStrategy<kPresortLfMerge2>},
    StrategyEntry{"presort-lf-merge2*", "presort-lf-merge2 with early termination (bounded error)",
                  "000 §5 PreSortLFMerge2*", ToleranceClass::Bounded, false,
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
                  "000 §5 PreSortCS*", ToleranceClass::Bounded, false,
                  &makeABufferStrategy<kPresortCsEarly>},
};

}  // namespace

std::span<const StrategyEntry> strategyRegistry() {
    return kStrategies;
}

Guarantee guaranteeOf(const StrategyEntry& entry, const StrategyOptions& options) {
    if (entry.exactWithAllLayers && options.peel.layers > 0) return {ToleranceClass::Approximate};
    switch (entry.tolerance) {
    case ToleranceClass::ExactWithinLayers:
        return {entry.tolerance, options.abuffer.postsortArray, 0.0};
    case ToleranceClass::Bounded: return {entry.tolerance, 0, options.abuffer.saturation};
    default: return {entry.tolerance};
    }
}

std::string guaranteeName(const Guarantee& g) {
    switch (g.kind) {
    case ToleranceClass::Exact: return "exact";
    case ToleranceClass::ExactWithinLayers: return "exact<=" + std::to_string(g.layers);
    case ToleranceClass::Bounded: return "bounded";
    case ToleranceClass::Approximate: break;
    }
    return "approximate";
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
