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

template <WeightedAverageStrategy::Resolve R>
std::unique_ptr<Strategy> makeWeightedAverage(const StrategyOptions&) {
    return std::make_unique<WeightedAverageStrategy>(R);
}

constexpr auto kExact = &fixedGuarantee<ToleranceClass::Exact>;
constexpr auto kApproximate = &fixedGuarantee<ToleranceClass::Approximate>;

constexpr std::array kStrategies = {
    StrategyEntry{.id = "opaque",
                  .summary = "z-buffer only, alpha ignored (exact for opaque scenes)",
                  .source = "002 §4 \"None\"",
                  .guarantee = kExact,
                  .ignoresAlpha = true,
                  .create = &make<OpaqueStrategy>},
    StrategyEntry{.id = "blend-unsorted",
                  .summary =
                      "over blending in submission order (exact only if drawn back to front)",
                  .source = "002 §2.3, §3.2 \"delayed blend\"",
                  .guarantee = kApproximate,
                  .create = &make<BlendUnsortedStrategy>},
    StrategyEntry{.id = "additive",
                  .summary =
                      "colour += fragment colour, saturating (approximate, order-independent)",
                  .source = "002 §2.4.1",
                  .guarantee = kApproximate,
                  .create = &make<AdditiveBlendStrategy>},
    StrategyEntry{.id = "multiplicative",
                  .summary = "colour *= fragment colour (approximate, order-independent)",
                  .source = "002 §2.4.2",
                  .guarantee = kApproximate,
                  .create = &make<MultiplicativeBlendStrategy>},
    StrategyEntry{
        .id = "sorted-object",
        .summary = "draws sorted by bounding-box centre, over blending back to front, depth write "
                   "off (exact only where objects separate in depth)",
        .source = "001 §2.3.1",
        .guarantee = kApproximate,
        .create = &make<SortedObjectStrategy>,
        .drawOrder = DrawOrder::ObjectsBackToFront},
    StrategyEntry{.id = "sorted-object-zwrite",
                  .summary =
                      "sorted-object with depth test and write on: surfaces behind a nearer one "
                      "drawn earlier are lost",
                  .source = "002 §3.2 \"depth sorted\", §4.6.2, §4.8",
                  .guarantee = kApproximate,
                  .create = &make<SortedObjectDepthWriteStrategy>,
                  .drawOrder = DrawOrder::ObjectsBackToFront},
    StrategyEntry{.id = "sorted-triangle",
                  .summary =
                      "every triangle sorted by its centroid, over blending back to front (the "
                      "painter's algorithm; wrong where triangles intersect or overlap cyclically)",
                  .source = "000 §2.3",
                  .guarantee = kApproximate,
                  .create = &make<SortedTriangleStrategy>,
                  .drawOrder = DrawOrder::TrianglesBackToFront},
    StrategyEntry{
        .id = "wboit",
        .summary = "weighted blended OIT: weighted average colour, exact coverage (--wboit-weight)",
        .source = "001 §2.3.4, §3.3; McGuire & Bavoil 2013",
        .guarantee = kApproximate,
        .create = &makeWboit<false>,
        .options = kWboitOptions},
    StrategyEntry{.id = "wboit-prepass",
                  .summary =
                      "wboit weighting each fragment by its depth behind the pixel's nearest "
                      "transparent surface (depth pre-pass)",
                  .source = "001 §3.3 (pre-pass variant)",
                  .guarantee = kApproximate,
                  .create = &makeWboit<true>,
                  .options = kWboitOptions},
    StrategyEntry{.id = "weighted-sum",
                  .summary =
                      "sum of the premultiplied colours over 1 - sum of alphas (approximate; "
                      "over-bright, and negative where the alphas sum past 1)",
                  .source = "Meshkin 2007",
                  .guarantee = kApproximate,
                  .create = &makeWeightedAverage<WeightedAverageStrategy::Resolve::Sum>},
    StrategyEntry{.id = "weighted-average",
                  .summary = "the fragments replaced by n copies of their average colour and alpha "
                             "(approximate; VTK's default OIT pass)",
                  .source = "Bavoil & Myers 2008 (weighted average)",
                  .guarantee = kApproximate,
                  .create = &makeWeightedAverage<WeightedAverageStrategy::Resolve::Average>},
    StrategyEntry{
        .id = "kbuffer",
        .summary = "the K nearest fragments sorted per pixel, the rest dropped, blended unsorted "
                   "behind or merged (--kbuffer-k, --kbuffer-overflow; exact within K)",
        .source = "Bavoil et al. 2007; nvpro vk_order_independent_transparency",
        .guarantee = &layersGuarantee<kKBufferKOption>,
        .create = &makeKBuffer,
        .options = kKBufferOptions,
        .sizedBy = &kKBufferKOption},
    StrategyEntry{
        .id = "mlab",
        .summary = "multi-layer alpha blending: N layers sorted per pixel, the two farthest merged "
                   "on overflow (--mlab-layers; exact within N)",
        .source = "Salvi & Vaidyanathan 2014",
        .guarantee = &layersGuarantee<kMlabLayersOption>,
        .create = &makeMlab,
        .options = kMlabOptions,
        .sizedBy = &kMlabLayersOption},
    StrategyEntry{.id = "mlab-bucket",
                  .summary =
                      "MLAB in depth buckets: each pixel's depth cut into B buckets of N layers, "
                      "merges kept inside a bucket (--mlab-buckets, --mlab-bucket-layers; exact "
                      "within N)",
                  .source = "Kern et al. 2020 (PixelSyncOIT's MLABBucket)",
                  .guarantee = &layersGuarantee<kMlabBucketLayersOption>,
                  .create = &make<MlabBucketStrategy>,
                  .options = kMlabBucketOptions,
                  .sizedBy = &kMlabBucketsOption},
    StrategyEntry{.id = "hybrid",
                  .summary =
                      "the K nearest sorted and exact, the rest a weighted average behind them "
                      "(--hybrid-k; exact within K)",
                  .source = "Maule et al. 2013",
                  .guarantee = &layersGuarantee<kHybridKOption>,
                  .create = &makeHybrid,
                  .options = kHybridOptions,
                  .sizedBy = &kHybridKOption},
    StrategyEntry{
        .id = "adaptive",
        .summary = "adaptive transparency: each pixel's visibility function compressed to N nodes "
                   "(least area change), then every fragment composited with it "
                   "(--adaptive-nodes; exact within N)",
        .source = "Salvi et al. 2011",
        .guarantee = &layersGuarantee<kAdaptiveNodesOption>,
        .create = &make<AdaptiveStrategy>,
        .options = kAdaptiveOptions,
        .sizedBy = &kAdaptiveNodesOption},
    StrategyEntry{
        .id = "mboit",
        .summary = "moment-based OIT: each pixel's absorbance over depth kept as 4, 6, 8 power or "
                   "2, 3, 4 trigonometric moments, the transmittance in front of each fragment "
                   "bounded from them (--mboit-moments, --mboit-storage, --mboit-overestimation; "
                   "approximate)",
        .source = "Münstermann et al. 2018",
        .guarantee = kApproximate,
        .create = &make<MomentStrategy>,
        .options = kMboitOptions,
        .sizedBy = &kMboitMomentsOption},
    StrategyEntry{
        .id = "stochastic",
        .summary = "stochastic transparency: S coverage samples per pixel, a stochastic depth "
                   "buffer, alpha-corrected (--stochastic-samples; approximate, noise ~ 1/sqrt(S))",
        .source = "Enderton et al. 2010",
        .guarantee = kApproximate,
        .create = &make<StochasticStrategy>,
        .options = kStochasticOptions,
        .sizedBy = &kStochasticSamplesOption},
    StrategyEntry{.id = "peel",
                  .summary =
                      "depth peeling, one layer per pass until none is left, or --peel-layers K "
                      "passes (exact when every layer is peeled)",
                  .source = "002 §2.4.3, Listing 2.1; 001 §2.3.2",
                  .guarantee = &peelingGuarantee,
                  .create = &make<DepthPeelingStrategy>,
                  .options = kDepthPeelOptions,
                  .sizedBy = &kPeelLayersOption},
    StrategyEntry{.id = "dual-peel",
                  .summary =
                      "dual depth peeling, nearest and farthest layer per pass: ceil(K/2)+1 passes "
                      "(exact when every layer is peeled)",
                  .source = "Bavoil & Myers 2008",
                  .guarantee = &peelingGuarantee,
                  .create = &make<DualDepthPeelingStrategy>,
                  .options = kPeelOptions},
    StrategyEntry{.id = "ppll-postsort",
                  .summary =
                      "linked lists, insertion sort of up to 16/32/64 fragments at resolve (exact "
                      "within the array)",
                  .source = "000 §5 PostSort, 001 §3.4",
                  .guarantee = &abufferGuarantee<kPpllPostSort>,
                  .create = &makeABufferStrategy<kPpllPostSort>,
                  .options = abufferOptions<kPpllPostSort>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
    StrategyEntry{.id = "ppll-postmerge16",
                  .summary = "linked lists, chunks of 16 sorted and merged at resolve (exact)",
                  .source = "000 §5 PostMerge16",
                  .guarantee = &abufferGuarantee<kPpllPostMerge16>,
                  .create = &makeABufferStrategy<kPpllPostMerge16>,
                  .options = abufferOptions<kPpllPostMerge16>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
    StrategyEntry{.id = "presort-lf",
                  .summary = "lock-free insertion sort on 64-bit CAS (exact)",
                  .source = "000 §4.2, §5 PreSortLF",
                  .guarantee = &abufferGuarantee<kPresortLf>,
                  .create = &makeABufferStrategy<kPresortLf>,
                  .options = abufferOptions<kPresortLf>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
    StrategyEntry{
        .id = "presort-lf*",
        .summary = "presort-lf with early termination at the saturation threshold (bounded error)",
        .source = "000 §4.2 Fig. 6, §5 PreSortLF*",
        .guarantee = &abufferGuarantee<kPresortLfEarly>,
        .create = &makeABufferStrategy<kPresortLfEarly>,
        .options = abufferOptions<kPresortLfEarly>(),
        .contended = true,
        .lightGrid = true,
        .deep = true},
    StrategyEntry{.id = "presort-lf-merge2",
                  .summary = "two lock-free sorted lists per pixel, merged (exact)",
                  .source = "000 §5 PreSortLFMerge2",
                  .guarantee = &abufferGuarantee<kPresortLfMerge2>,
                  .create = &makeABufferStrategy<kPresortLfMerge2>,
                  .options = abufferOptions<kPresortLfMerge2>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
    StrategyEntry{.id = "presort-lf-merge2*",
                  .summary = "presort-lf-merge2 with early termination (bounded error)",
                  .source = "000 §5 PreSortLFMerge2*",
                  .guarantee = &abufferGuarantee<kPresortLfMerge2Early>,
                  .create = &makeABufferStrategy<kPresortLfMerge2Early>,
                  .options = abufferOptions<kPresortLfMerge2Early>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
    StrategyEntry{.id = "presort-lf-bp",
                  .summary =
                      "presort-lf with a back pointer to the last record: O(1) insertion front to "
                      "back (exact)",
                  .source = "000 §6 (future work: back-pointer semantics)",
                  .guarantee = &abufferGuarantee<kPresortLfBp>,
                  .create = &makeABufferStrategy<kPresortLfBp>,
                  .options = abufferOptions<kPresortLfBp>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
    StrategyEntry{.id = "presort-cs",
                  .summary = "insertion sort under a per-pixel spin lock (exact)",
                  .source = "000 §5 PreSortCS",
                  .guarantee = &abufferGuarantee<kPresortCs>,
                  .create = &makeABufferStrategy<kPresortCs>,
                  .options = abufferOptions<kPresortCs>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
    StrategyEntry{.id = "presort-cs*",
                  .summary = "presort-cs with early termination (bounded error)",
                  .source = "000 §5 PreSortCS*",
                  .guarantee = &abufferGuarantee<kPresortCsEarly>,
                  .create = &makeABufferStrategy<kPresortCsEarly>,
                  .options = abufferOptions<kPresortCsEarly>(),
                  .contended = true,
                  .lightGrid = true,
                  .deep = true},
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
