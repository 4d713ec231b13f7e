// The qualitative claims of the bounded-memory and weighted techniques' papers, measured
// against the ground truth: the k-buffer's error falls as K grows, and blending the overflow
// behind the K nearest (nvpro's tail blending) beats dropping it; MLAB's error falls with N
// and grows with depth; hybrid transparency beats weighted blending; adaptive transparency
// improves with its nodes; Bavoil & Myers' weighted average repairs the over-bright weighted
// sum of Meshkin; stochastic transparency's noise falls as 1 / sqrt(S); moment-based OIT beats
// weighted blending and comes closer with more moments; MLAB's depth buckets help as they
// multiply.
#include "app/image_comparison.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"

#include "tests/support/loaded_scene.h"

#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

namespace oitref {
namespace {

using Loaded = test::LoadedScene;

double meanError(const Loaded& l, const ReferenceResult& truth, const std::string& id,
                 const StrategyOptions& options = {}) {
    const RenderResult r =
        render(l.input(), l.scene.background, id, {2, ExecutionMode::TileParallel, options});
    return compareImages(r.image, truth.image, 1e-5).meanAbs;
}

class DeepScenes : public testing::TestWithParam<const char*> {};

TEST_P(DeepScenes, KBufferErrorFallsWithKAndTailBlendingBeatsDropping) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    double lastDrop = 1e9, lastTail = 1e9;
    for (const int k : {1, 2, 4, 8}) {
        const auto error = [&](const char* policy) {
            return meanError(l, truth, "kbuffer",
                             {{"kbuffer-k", std::to_string(k)}, {"kbuffer-overflow", policy}});
        };
        const double drop = error("drop"), tail = error("tail-blend");
        const std::string what = std::string(GetParam()) + " K=" + std::to_string(k);
        EXPECT_LT(tail, drop) << what;
        EXPECT_LT(drop, lastDrop) << what;
        EXPECT_LT(tail, lastTail) << what;
        lastDrop = drop;
        lastTail = tail;
        std::cout << "[ measured ] " << what << ": mean abs drop " << drop << ", tail-blend "
                  << tail << "\n";
    }
}

TEST_P(DeepScenes, WeightedAverageIsCloserThanTheWeightedSum) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    const double sum = meanError(l, truth, "weighted-sum");
    const double average = meanError(l, truth, "weighted-average");
    EXPECT_LT(average, 0.5 * sum) << GetParam();
    std::cout << "[ measured ] " << GetParam() << ": mean abs weighted-sum " << sum
              << ", weighted-average " << average << "\n";
}

// Salvi & Vaidyanathan: MLAB's error falls as N grows; Maule et al.: with the K nearest exact,
// hybrid transparency is closer than weighted blending, which approximates every layer.
TEST_P(DeepScenes, MlabErrorFallsWithNAndHybridBeatsWeightedBlending) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    double last = 1e9;
    for (const int n : {1, 2, 4, 8}) {
        const double e = meanError(l, truth, "mlab", {{"mlab-layers", std::to_string(n)}});
        EXPECT_LT(e, last) << GetParam() << " N=" << n;
        last = e;
        std::cout << "[ measured ] " << GetParam() << " mlab N=" << n << ": mean abs " << e << "\n";
    }
    const double hybrid = meanError(l, truth, "hybrid");
    const double wboit = meanError(l, truth, "wboit");
    EXPECT_LT(hybrid, wboit) << GetParam();
    std::cout << "[ measured ] " << GetParam() << ": mean abs hybrid (K = 4) " << hybrid
              << ", wboit " << wboit << "\n";
}

// Enderton et al.: the error of stochastic transparency is noise that falls as 1 / sqrt(S):
// from 8 to 32 samples the RMSE halves (within a factor of 1.4 either way, for this scene's
// finite number of pixels and its stratified masks).
TEST_P(DeepScenes, StochasticNoiseFallsAsOneOverTheRootOfTheSamples) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    std::vector<double> rmse;
    for (const char* samples : {"8", "16", "32"}) {
        const RenderResult r = render(
            l.input(), l.scene.background, "stochastic",
            {2, ExecutionMode::TileParallel, StrategyOptions{{"stochastic-samples", samples}}});
        rmse.push_back(compareImages(r.image, truth.image, 1e-5).rmse);
        std::cout << "[ measured ] " << GetParam() << " stochastic S=" << samples << ": RMSE "
                  << rmse.back() << "\n";
    }
    EXPECT_LT(rmse[1], rmse[0]) << GetParam();
    EXPECT_LT(rmse[2], rmse[1]) << GetParam();
    EXPECT_GT(rmse[0] / rmse[2], 2.0 / 1.4) << GetParam();
    EXPECT_LT(rmse[0] / rmse[2], 2.0 * 1.4) << GetParam();
}

// Salvi et al.: compressing the visibility function to more nodes brings adaptive
// transparency closer to the exact composite, and with 8 nodes it is far closer than
// weighted blending.
TEST_P(DeepScenes, AdaptiveErrorFallsWithTheNodesAndBeatsWeightedBlending) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    double last = 1e9;
    for (const int n : {1, 2, 4, 8}) {
        const double e = meanError(l, truth, "adaptive", {{"adaptive-nodes", std::to_string(n)}});
        EXPECT_LT(e, last) << GetParam() << " N=" << n;
        last = e;
        std::cout << "[ measured ] " << GetParam() << " adaptive N=" << n << ": mean abs " << e
                  << "\n";
    }
    EXPECT_LT(last, 0.5 * meanError(l, truth, "wboit")) << GetParam();
}

// Münstermann et al.: moment-based OIT is closer than weighted blending with any moments, and
// more moments come closer: every step for the trigonometric ones, from 4 to 8 for the power
// ones (from 6 to 8 the hairball measures no gain: 2.48e-3 and 2.53e-3, the larger bias of 8
// power moments blurring what they resolve). 16-bit storage costs accuracy.
TEST_P(DeepScenes, MboitBeatsWeightedBlendingAndMoreMomentsComeCloser) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    const double wboit = meanError(l, truth, "wboit");
    double last = 1e9;
    for (const char* moments : {"trig2", "trig3", "trig4"}) {
        const double e = meanError(l, truth, "mboit", {{"mboit-moments", moments}});
        EXPECT_LT(e, last) << GetParam() << " " << moments;
        EXPECT_LT(e, wboit) << GetParam() << " " << moments;
        last = e;
        std::cout << "[ measured ] " << GetParam() << " mboit " << moments << ": mean abs " << e
                  << " (wboit " << wboit << ")\n";
    }
    const double power4 = meanError(l, truth, "mboit");
    const double power8 = meanError(l, truth, "mboit", {{"mboit-moments", "power8"}});
    const double unorm = meanError(l, truth, "mboit", {{"mboit-storage", "unorm16"}});
    EXPECT_LT(power4, wboit) << GetParam();
    EXPECT_LT(power8, power4) << GetParam();
    EXPECT_LT(power4, unorm) << GetParam();
    std::cout << "[ measured ] " << GetParam() << " mboit: mean abs power4 " << power4
              << " (unorm16 " << unorm << "), power8 " << power8 << "\n";
}

// PixelSyncOIT's depth buckets: at N layers a bucket, more buckets come closer (B = 1 is MLAB
// with N layers). At equal memory one MLAB of B N layers measures closer on these scenes
// (deep: 3.3e-5 for 2 buckets of 2 layers, 4.8e-6 for MLAB with 4; the hairball 1.1e-3 and
// 5.7e-4): keeping the nearest layers exact beats spreading them over depth here.
TEST_P(DeepScenes, MlabBucketErrorFallsWithTheBuckets) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    double last = 1e9;
    for (const char* buckets : {"1", "2", "4", "8"}) {
        const double e = meanError(l, truth, "mlab-bucket",
                                   {{"mlab-buckets", buckets}, {"mlab-bucket-layers", "2"}});
        EXPECT_LT(e, last) << GetParam() << " B=" << buckets;
        last = e;
        std::cout << "[ measured ] " << GetParam() << " mlab-bucket B=" << buckets
                  << " N=2: mean abs " << e << "\n";
    }
}

// Over many layers spread in depth, more power moments come closer too.
TEST(MboitFindings, MorePowerMomentsComeCloserOverSpreadLayers) {
    const Loaded l("planes:alpha=0.3", 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    double last = 1e9;
    for (const char* moments : {"power4", "power6", "power8"}) {
        const double e = meanError(l, truth, "mboit", {{"mboit-moments", moments}});
        EXPECT_LT(e, last) << moments;
        last = e;
        std::cout << "[ measured ] planes:alpha=0.3 mboit " << moments << ": mean abs " << e
                  << "\n";
    }
}

// MLAB's error grows with depth complexity: more of the soup's triangles over each pixel,
// arriving unsorted, at a fixed N.
TEST(MlabFindings, ErrorGrowsWithDepthComplexity) {
    double last = 0;
    for (const int count : {250, 1000, 4000}) {
        const Loaded l("soup:count=" + std::to_string(count) + ",width=96,height=96");
        const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
        const double e = meanError(l, truth, "mlab", {{"mlab-layers", "2"}});
        EXPECT_GT(e, last) << count << " triangles";
        last = e;
        std::cout << "[ measured ] soup:count=" << count << " mlab N=2: mean abs " << e << "\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, DeepScenes,
                         testing::Values("deep", "hairball:count=400", "engine"),
                         test::SceneSpecName());

}  // namespace
}  // namespace oitref
