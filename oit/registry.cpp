// The strategy registry: the one table of ids, summaries, sources, guarantees, factories and
// options.
#include "registry.h"

#include "abuffer_strategy.h"
#include "adaptive.h"
#include "additive_blend.h"
#include "blend_unsorted.h"
#include "dual_peel.h"
#include "hybrid.h"
#include "kbuffer.h"
#include "mboit.h"
#include "mlab.h"
#include "mlab_bucket.h"
#include "multiplicative_blend.h"
#include "opaque.h"
#include "peel.h"
#include "sorted_blend.h"
#include "stochastic.h"
#include "wboit.h"
#include "weighted_average.h"

#include <algorithm>
#include <array>
#include <type_traits>

namespace oitref {

namespace {

template <class S> std::unique_ptr<Strategy> make(const StrategyOptions& o) {
    if constexpr (std::is_constructible_v<S, const StrategyOptions&>)
        return std::make_unique<S>(o);
    else
        return std::make_unique<S>();
}

template <bool kPrepass> std::unique_ptr<Strategy> makeWboit(const StrategyOptions& o) {
    return std::make_unique<WeightedBlendStrategy>(o, kPrepass);
}

template <class S> std::unique_ptr<Strategy> makePeeling(const StrategyOptions& o) {
    return std::make_unique<S>(o);
}

template <WeightedAverageStrategy::Resolve R>
std::unique_ptr<Strategy> makeWeightedAverage(const StrategyOptions&) {
    return std::make_unique<WeightedAverageStrategy>(R);
}

constexpr auto kExact = &fixedGuarantee<ToleranceClass::Exact>;
constexpr auto kApproximate = &fixedGuarantee<ToleranceClass::Approximate>;

constexpr std::array kStrategies = {
    StrategyEntry{"opaque", "z-buffer only, alpha ignored (exact for opaque scenes)",
                  "002 §4 \"None\"", kExact, true, &make<OpaqueStrategy>},
    StrategyEntry{
        "blend-unsorted", "over blending in submission order (exact only if drawn back to front)",
        "002 §2.3, §3.2 \"delayed blend\"", kApproximate, false, &make<BlendUnsortedStrategy>},
    StrategyEntry{"additive",
                  "colour += fragment colour, saturating (approximate, order-independent)",
                  "002 §2.4.1", kApproximate, false, &make<AdditiveBlendStrategy>},
    StrategyEntry{"multiplicative", "colour *= fragment colour (approximate, order-independent)",
                  "002 §2.4.2", kApproximate, false, &make<MultiplicativeBlendStrategy>},
    StrategyEntry{"sorted-object",
                  "draws sorted by bounding-box centre, over blending back to front, depth write "
                  "off (exact only where objects separate in depth)",
                  "001 §2.3.1", kApproximate, false, &make<SortedObjectStrategy>},
    StrategyEntry{"sorted-object-zwrite",
                  "sorted-object with depth test and write on: surfaces behind a nearer one "
                  "drawn earlier are lost",
                  "002 §3.2 \"depth sorted\", §4.6.2, §4.8", kApproximate, false,
                  &make<SortedObjectDepthWriteStrategy>},
    StrategyEntry{"sorted-triangle",
                  "every triangle sorted by its centroid, over blending back to front (the "
                  "painter's algorithm; wrong where triangles intersect or overlap cyclically)",
                  "000 §2.3", kApproximate, false, &make<SortedTriangleStrategy>},
    StrategyEntry{"wboit",
                  "weighted blended OIT: weighted average colour, exact coverage (--wboit-weight)",
                  "001 §2.3.4, §3.3; McGuire & Bavoil 2013", kApproximate, false, &makeWboit<false>,
                  kWboitOptions},
    StrategyEntry{"wboit-prepass",
                  "wboit weighting each fragment by its depth behind the pixel's nearest "
                  "transparent surface (depth pre-pass)",
                  "001 §3.3 (pre-pass variant)", kApproximate, false, &makeWboit<true>,
                  kWboitOptions},
    StrategyEntry{"weighted-sum",
                  "sum of the premultiplied colours over 1 - sum of alphas (approximate; "
                  "over-bright, and negative where the alphas sum past 1)",
                  "Meshkin 2007", kApproximate, false,
                  &makeWeightedAverage<WeightedAverageStrategy::Resolve::Sum>},
    StrategyEntry{"weighted-average",
                  "the fragments replaced by n copies of their average colour and alpha "
                  "(approximate; VTK's default OIT pass)",
                  "Bavoil & Myers 2008 (weighted average)", kApproximate, false,
                  &makeWeightedAverage<WeightedAverageStrategy::Resolve::Average>},
    StrategyEntry{"kbuffer",
                  "the K nearest fragments sorted per pixel, the rest dropped, blended unsorted "
                  "behind or merged (--kbuffer-k, --kbuffer-overflow; exact within K)",
                  "Bavoil et al. 2007; nvpro vk_order_independent_transparency", &kbufferGuarantee,
                  false, &makeKBuffer, kKBufferOptions},
    StrategyEntry{"mlab",
                  "multi-layer alpha blending: N layers sorted per pixel, the two farthest merged "
                  "on overflow (--mlab-layers; exact within N)",
                  "Salvi & Vaidyanathan 2014", &mlabGuarantee, false, &makeMlab, kMlabOptions},
    StrategyEntry{"mlab-bucket",
                  "MLAB in depth buckets: each pixel's depth cut into B buckets of N layers, "
                  "merges kept inside a bucket (--mlab-buckets, --mlab-bucket-layers; exact "
                  "within N)",
                  "Kern et al. 2020 (PixelSyncOIT's MLABBucket)", &mlabBucketGuarantee, false,
                  &make<MlabBucketStrategy>, kMlabBucketOptions},
    StrategyEntry{"hybrid",
                  "the K nearest sorted and exact, the rest a weighted average behind them "
                  "(--hybrid-k; exact within K)",
                  "Maule et al. 2013", &hybridGuarantee, false, &makeHybrid, kHybridOptions},
    StrategyEntry{"adaptive",
                  "adaptive transparency: each pixel's visibility function compressed to N nodes "
                  "(least area change), then every fragment composited with it "
                  "(--adaptive-nodes; exact within N)",
                  "Salvi et al. 2011", &adaptiveGuarantee, false, &make<AdaptiveStrategy>,
                  kAdaptiveOptions},
    StrategyEntry{"mboit",
                  "moment-based OIT: each pixel's absorbance over depth kept as 4, 6, 8 power or "
                  "2, 3, 4 trigonometric moments, the transmittance in front of each fragment "
                  "bounded from them (--mboit-moments, --mboit-storage, --mboit-overestimation; "
                  "approximate)",
                  "Münstermann et al. 2018", kApproximate, false, &make<MomentStrategy>,
                  kMboitOptions},
    StrategyEntry{"stochastic",
                  "stochastic transparency: S coverage samples per pixel, a stochastic depth "
                  "buffer, alpha-corrected (--stochastic-samples; approximate, noise ~ 1/sqrt(S))",
                  "Enderton et al. 2010", kApproximate, false, &make<StochasticStrategy>,
                  kStochasticOptions},
    StrategyEntry{"peel",
                  "depth peeling, one layer per pass until none is left, or --peel-layers K "
                  "passes (exact when every layer is peeled)",
                  "002 §2.4.3, Listing 2.1; 001 §2.3.2", &peelingGuarantee, false,
                  &makePeeling<DepthPeelingStrategy>, kPeelOptions},
    StrategyEntry{"dual-peel",
                  "dual depth peeling, nearest and farthest layer per pass: ceil(K/2)+1 passes "
                  "(exact when every layer is peeled)",
                  "Bavoil & Myers 2008", &peelingGuarantee, false,
                  &makePeeling<DualDepthPeelingStrategy>, kPeelOptions},
    StrategyEntry{"ppll-postsort",
                  "linked lists, insertion sort of up to 16/32/64 fragments at resolve (exact "
                  "within the array)",
                  "000 §5 PostSort, 001 §3.4", &abufferGuarantee<kPpllPostSort>, false,
                  &makeABufferStrategy<kPpllPostSort>, abufferOptions<kPpllPostSort>()},
    StrategyEntry{"ppll-postmerge16",
                  "linked lists, chunks of 16 sorted and merged at resolve (exact)",
                  "000 §5 PostMerge16", &abufferGuarantee<kPpllPostMerge16>, false,
                  &makeABufferStrategy<kPpllPostMerge16>, abufferOptions<kPpllPostMerge16>()},
    StrategyEntry{"presort-lf", "lock-free insertion sort on 64-bit CAS (exact)",
                  "000 §4.2, §5 PreSortLF", &abufferGuarantee<kPresortLf>, false,
                  &makeABufferStrategy<kPresortLf>, abufferOptions<kPresortLf>()},
    StrategyEntry{"presort-lf*",
                  "presort-lf with early termination at the saturation threshold (bounded error)",
                  "000 §4.2 Fig. 6, §5 PreSortLF*", &abufferGuarantee<kPresortLfEarly>, false,
                  &makeABufferStrategy<kPresortLfEarly>, abufferOptions<kPresortLfEarly>()},
    StrategyEntry{"presort-lf-merge2", "two lock-free sorted lists per pixel, merged (exact)",
                  "000 §5 PreSortLFMerge2", &abufferGuarantee<kPresortLfMerge2>, false,
                  &makeABufferStrategy<kPresortLfMerge2>, abufferOptions<kPresortLfMerge2>()},
    StrategyEntry{"presort-lf-merge2*", "presort-lf-merge2 with early termination (bounded error)",
                  "000 §5 PreSortLFMerge2*", &abufferGuarantee<kPresortLfMerge2Early>, false,
                  &makeABufferStrategy<kPresortLfMerge2Early>,
                  abufferOptions<kPresortLfMerge2Early>()},
    StrategyEntry{"presort-lf-bp",
                  "presort-lf with a back pointer to the last record: O(1) insertion front to "
                  "back (exact)",
                  "000 §6 (future work: back-pointer semantics)", &abufferGuarantee<kPresortLfBp>,
                  false, &makeABufferStrategy<kPresortLfBp>, abufferOptions<kPresortLfBp>()},
    StrategyEntry{"presort-cs", "insertion sort under a per-pixel spin lock (exact)",
                  "000 §5 PreSortCS", &abufferGuarantee<kPresortCs>, false,
                  &makeABufferStrategy<kPresortCs>, abufferOptions<kPresortCs>()},
    StrategyEntry{"presort-cs*", "presort-cs with early termination (bounded error)",
                  "000 §5 PreSortCS*", &abufferGuarantee<kPresortCsEarly>, false,
                  &makeABufferStrategy<kPresortCsEarly>, abufferOptions<kPresortCsEarly>()},
};

}  // namespace

std::span<const StrategyEntry> strategyRegistry() {
    return kStrategies;
}

std::span<const OptionSpec* const> strategyOptionSpecs() {
    static const std::vector<const OptionSpec*> specs = [] {
        std::vector<const OptionSpec*> all;
        for (const StrategyEntry& e : kStrategies)
            for (const OptionSpec* spec : e.options)
                if (std::find(all.begin(), all.end(), spec) == all.end()) all.push_back(spec);
        return all;
    }();
    return specs;
}

const OptionSpec* findStrategyOption(std::string_view name) {
    for (const OptionSpec* spec : strategyOptionSpecs())
        if (spec->name == name) return spec;
    return nullptr;
}

std::vector<std::string_view> strategiesReading(const OptionSpec& spec) {
    std::vector<std::string_view> ids;
    for (const StrategyEntry& e : kStrategies)
        if (std::find(e.options.begin(), e.options.end(), &spec) != e.options.end())
            ids.push_back(e.id);
    return ids;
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
