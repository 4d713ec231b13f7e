// The k-buffer and the weighted sum and average on the planes scene, against closed forms
// written here from the papers' definitions: the k-buffer keeps the K nearest quads whatever the
// order they arrive in, and each overflow policy leaves what its definition says behind them;
// the weighted resolves equal their formulas, exact for one layer; moment-based OIT is exact
// for one layer and keeps the exact coverage.
#include "oit/compositing.h"
#include "oit/mboit.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "oit/tile_targets.h"
#include "tests/support/planes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace oitref {
namespace {

using test::closedFormOver;
using test::expectWithin;
using test::planeColor;
using test::renderPlanes;

glm::dvec4 premultiplied(int i, double alpha) {
    const glm::dvec4 c = planeColor(i, alpha);
    return {glm::dvec3(c) * alpha, alpha};
}

std::string planes(int n, const char* order) {
    return "n=" + std::to_string(n) + ",alpha=0.5,width=32,height=32,order=" + order;
}

StrategyOptions kbuffer(int k, const char* overflow) {
    return {{"kbuffer-k", std::to_string(k)}, {"kbuffer-overflow", overflow}};
}

TEST(KBuffer, ExactWhenKCoversTheDepthComplexity) {
    for (const char* policy : {"drop", "tail-blend", "merge-nearest"})
        for (const char* order : {"b2f", "f2b"})
            for (const int k : {8, 9, 32}) {
                const RenderResult r =
                    renderPlanes(planes(8, order), "kbuffer", glm::vec4(0.0f), kbuffer(k, policy));
                const std::string what =
                    std::string(policy) + " " + order + " K=" + std::to_string(k);
                expectWithin(r.image, closedFormOver(8, 0.5), 1e-6, what);
                EXPECT_EQ(r.stats.report.counter("overflow_fragments"), 0.0) << what;
                EXPECT_TRUE(r.stats.report.warnings.empty()) << what;
            }
}

TEST(KBuffer, DropKeepsTheKNearestInEitherOrder) {
    for (const char* order : {"b2f", "f2b"})
        for (const int k : {1, 3, 7}) {
            const RenderResult r =
                renderPlanes(planes(8, order), "kbuffer", glm::vec4(0.0f), kbuffer(k, "drop"));
            const std::string what = std::string(order) + " K=" + std::to_string(k);
            expectWithin(r.image, closedFormOver(8, 0.5, k), 1e-6, what);
            EXPECT_EQ(r.stats.report.counter("overflow_fragments"), 32.0 * 32.0 * (8 - k)) << what;
            EXPECT_EQ(r.stats.report.counter("pixels_beyond_layers"), 32.0 * 32.0) << what;
            ASSERT_EQ(r.stats.report.warnings.size(), 1u) << what;
        }
}

// Tail blending: drawn back to front, each nearer quad evicts the farthest kept, so the tail
// receives the far quads farthest first and blends them in the right order: exact. Drawn front
// to back, the K nearest arrive first and every later quad goes to the tail nearest first, so
// the tail is composited in reverse: over(L_{n-1}, ... over(L_K, background)).
TEST(KBuffer, TailBlendIsTheKNearestOverTheRestUnsorted) {
    const int n = 8, k = 3;
    const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
    const glm::dvec4 bg(background);
    const glm::dvec4 front = closedFormOver(n, 0.5, k);
    glm::dvec4 reversed = bg, sorted = bg;
    for (int i = k; i < n; ++i) reversed = premultiplied(i, 0.5) + (1.0 - 0.5) * reversed;
    for (int i = n - 1; i >= k; --i) sorted = premultiplied(i, 0.5) + (1.0 - 0.5) * sorted;
    const RenderResult b2f =
        renderPlanes(planes(n, "b2f"), "kbuffer", background, kbuffer(k, "tail-blend"));
    expectWithin(b2f.image, front + (1.0 - front.a) * sorted, 1e-6, "b2f");
    const RenderResult f2b =
        renderPlanes(planes(n, "f2b"), "kbuffer", background, kbuffer(k, "tail-blend"));
    expectWithin(f2b.image, front + (1.0 - front.a) * reversed, 1e-6, "f2b");
    EXPECT_GT(test::maxErrorTo(f2b.image, closedFormOver(n, 0.5) + std::pow(0.5, n) * bg), 1e-3)
        << "reversed, the tail must differ from the exact composite";
}

// Merging neighbours in depth order, the nearer under the farther, loses nothing while every
// new fragment arrives behind or in front of all kept ones (sorted submission either way):
// merge-nearest is then exact even with K = 2; and whatever the order, the coverage (alpha) is
// exact, since under composes transmittances exactly.
TEST(KBuffer, MergeNearestIsExactForSortedArrivalAndAlwaysKeepsCoverage) {
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r = renderPlanes(planes(16, order), "kbuffer", glm::vec4(0.0f),
                                            kbuffer(2, "merge-nearest"));
        expectWithin(r.image, closedFormOver(16, 0.5), 1e-6, order);
        EXPECT_EQ(r.stats.report.counter("overflow_fragments"), 32.0 * 32.0 * 14) << order;
    }
    Scene scene = loadScene("soup:count=3000,width=64,height=64");
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    const RenderResult exact = render(in, scene.background, "presort-lf", {2});
    const RenderResult merged =
        render(in, scene.background, "kbuffer",
               {2, ExecutionMode::TileParallel, kbuffer(2, "merge-nearest")});
    double alpha = 0, color = 0;
    for (std::size_t i = 0; i < exact.image.color.size(); ++i) {
        const glm::vec4 d = glm::abs(merged.image.color[i] - exact.image.color[i]);
        alpha = std::max(alpha, double(d.a));
        color = std::max({color, double(d.r), double(d.g), double(d.b)});
    }
    EXPECT_LE(alpha, 1e-5);
    EXPECT_GT(color, 1e-3) << "the soup arrives unsorted: colours are approximate";
    EXPECT_GT(merged.stats.report.counter("overflow_fragments"), 0.0);
}

// Memory per pixel, as a GPU would need it: 32 B of colour, depth and count, K + 1 slots of a
// 12 B depth key and 16 B of colour, and the slot count; with the hybrid's tail, 20 B more.
TEST(KBuffer, BytesPerPixelAreItsBuffers) {
    for (const int k : {1, 8, 32}) {
        const RenderResult r =
            renderPlanes(planes(4, "b2f"), "kbuffer", glm::vec4(0.0f), kbuffer(k, "drop"));
        EXPECT_EQ(r.stats.bytesPerPixel, 32.0 + 28.0 * (k + 1) + 1.0) << k;
        const RenderResult h = renderPlanes(planes(4, "b2f"), "hybrid", glm::vec4(0.0f),
                                            {{"hybrid-k", std::to_string(k)}});
        EXPECT_EQ(h.stats.bytesPerPixel, 32.0 + 28.0 * (k + 1) + 1.0 + 20.0) << k;
    }
    EXPECT_EQ(renderPlanes(planes(4, "b2f"), "weighted-average").stats.bytesPerPixel, 48.0);
    // Measured, not modelled: one renderer running hybrid and then the k-buffer (which share
    // their scratch type) reports each its own bytes.
    Scene scene = loadScene("planes:" + planes(4, "b2f"));
    const std::vector<Draw> draws = scene.draws();
    Renderer renderer(RenderOptions{2, ExecutionMode::TileParallel});
    Image image;
    renderer.render(frameInput(scene, 0, draws), scene.background, "hybrid", image);
    const RenderStats k =
        renderer.render(frameInput(scene, 0, draws), scene.background, "kbuffer", image);
    EXPECT_EQ(k.bytesPerPixel, 32.0 + 28.0 * (8 + 1) + 1.0);
    // A 32x32 frame is one tile: one worker's scratch, which holds the row kernels' padding too
    // (left out of the bytes per pixel, as a GPU would not need it).
    EXPECT_EQ(k.strategyBufferBytes,
              std::size_t(4096 * (32 + 28 * 9 + 1)) + TileTargets::kPaddingBytes);
    EXPECT_EQ(renderPlanes(planes(4, "b2f"), "opaque").stats.bytesPerPixel, 32.0);
}

TEST(KBuffer, OptionsAreChecked) {
    StrategyOptions o;
    for (const char* k : {"0", "33", "2.5", "nan"})
        EXPECT_THROW(o.set("kbuffer-k", k), std::invalid_argument) << k;
    EXPECT_THROW(o.set("kbuffer-overflow", "blend"), std::invalid_argument);
    const Guarantee g = guaranteeOf(*findStrategy("kbuffer"), kbuffer(5, "drop"));
    EXPECT_EQ(g.kind, ToleranceClass::ExactWithinLayers);
    EXPECT_EQ(g.layers, 5);
}

// MLAB merges the two farthest layers: with sorted arrival either way the merged layers are
// always neighbours in the exact order, so even one layer gives the exact composite; the
// count of merges is every fragment beyond N.
TEST(Mlab, SortedArrivalIsExactWithAnyNumberOfLayers) {
    for (const char* order : {"b2f", "f2b"})
        for (const int n : {1, 2, 4}) {
            const RenderResult r = renderPlanes(planes(16, order), "mlab", glm::vec4(0.0f),
                                                {{"mlab-layers", std::to_string(n)}});
            const std::string what = std::string(order) + " N=" + std::to_string(n);
            expectWithin(r.image, closedFormOver(16, 0.5), 1e-6, what);
            EXPECT_EQ(r.stats.report.counter("overflow_fragments"), 32.0 * 32.0 * (16 - n)) << what;
        }
}

// Hybrid transparency: the K nearest over the weighted average (Bavoil & Myers) of the rest,
// whatever the order they arrive in.
TEST(Hybrid, IsTheKNearestOverTheWeightedAverageOfTheRest) {
    const int n = 10, k = 3;
    const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
    glm::dvec4 sum(0.0);
    for (int i = k; i < n; ++i) sum += premultiplied(i, 0.5);
    const double t = std::pow(1.0 - sum.a / (n - k), n - k);
    const glm::dvec4 tail =
        glm::dvec4(glm::dvec3(sum) / sum.a * (1.0 - t), 1.0 - t) + t * glm::dvec4(background);
    const glm::dvec4 front = closedFormOver(n, 0.5, k);
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r =
            renderPlanes(planes(n, order), "hybrid", background, {{"hybrid-k", std::to_string(k)}});
        expectWithin(r.image, front + (1.0 - front.a) * tail, 1e-6, order);
    }
    const RenderResult fits =
        renderPlanes(planes(n, "f2b"), "hybrid", background, {{"hybrid-k", "10"}});
    expectWithin(fits.image, closedFormOver(n, 0.5) + std::pow(0.5, n) * glm::dvec4(background),
                 1e-6, "K = n");
}

// Stochastic transparency: one layer sees all its samples (exact); the coverage is always the
// exact 1 - prod(1 - a) (the alpha correction); and the estimate is consistent: over the 4,096
// pixels of the planes, each with its own masks, the mean colour approaches the exact composite
// as S grows (the correction's bias falls as 1 / S), while single pixels scatter around it.
TEST(Stochastic, OneLayerIsExactCoverageIsExactAndTheMeanConverges) {
    std::vector<double> bias;
    for (const char* samples : {"8", "16", "32"}) {
        const StrategyOptions o{{"stochastic-samples", samples}};
        const RenderResult one = renderPlanes(planes(1, "b2f"), "stochastic", glm::vec4(0.0f), o);
        expectWithin(one.image, closedFormOver(1, 0.5), 1e-6, samples);
        const RenderResult r = renderPlanes("n=6,alpha=0.5,width=64,height=64,order=f2b",
                                            "stochastic", glm::vec4(0.0f), o);
        const glm::dvec4 exact = closedFormOver(6, 0.5);
        glm::dvec4 mean(0.0);
        double worst = 0;
        for (const glm::vec4& c : r.image.color) {
            ASSERT_NEAR(c.a, exact.a, 1e-6) << samples;
            mean += glm::dvec4(c) / double(r.image.color.size());
            worst = std::max(worst, double(glm::length(glm::dvec3(c) - glm::dvec3(exact))));
        }
        bias.push_back(glm::length(glm::dvec3(mean) - glm::dvec3(exact)));
        EXPECT_GT(worst, 1e-3) << samples << ": single pixels are noisy";
    }
    EXPECT_LT(bias[2], bias[0]);
    EXPECT_LT(bias[2], 2e-3);
}

// Adaptive transparency: with as many nodes as layers nothing is compressed and the
// visibility function is exact, in either order; with fewer, the removal keeps the last node,
// so what lies behind every layer is still seen through the exact total transmittance.
TEST(Adaptive, ExactWithEnoughNodesAndTheBackgroundThroughTheExactTransmittance) {
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r =
            renderPlanes(planes(8, order), "adaptive", glm::vec4(0.0f), {{"adaptive-nodes", "8"}});
        expectWithin(r.image, closedFormOver(8, 0.5), 1e-6, order);
    }
    // Black planes of alpha 0.5 over a white background: the colour is the background seen
    // through the total transmittance alone, whatever the nodes in between.
    for (const int n : {1, 2, 5}) {
        Scene scene = loadScene("planes:n=12,alpha=0.5,width=16,height=16,order=f2b");
        for (Material& m : scene.materials) std::get<UnlitMaterial>(m).color = glm::vec3(0.0f);
        scene.background = glm::vec4(1.0f);
        const std::vector<Draw> draws = scene.draws();
        const RenderResult r =
            render(frameInput(scene, 0, draws), scene.background, "adaptive",
                   {2, ExecutionMode::TileParallel, {{"adaptive-nodes", std::to_string(n)}}});
        const double t = std::pow(0.5, 12);
        for (const glm::vec4& c : r.image.color) ASSERT_NEAR(c.r, t, 1e-6) << n;
    }
}

// Meshkin's sum: sum(alpha_i c_i) + (1 - sum(alpha_i)) C_behind; exact for one layer.
TEST(WeightedSum, EqualsItsFormula) {
    const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
    for (const int n : {1, 2, 5}) {
        glm::dvec4 sum(0.0);
        for (int i = 0; i < n; ++i) sum += premultiplied(i, 0.5);
        const RenderResult r = renderPlanes(planes(n, "b2f"), "weighted-sum", background);
        expectWithin(r.image, sum + (1.0 - sum.a) * glm::dvec4(background), 1e-6,
                     "n=" + std::to_string(n));
    }
    const RenderResult one = renderPlanes(planes(1, "f2b"), "weighted-sum", background);
    expectWithin(one.image, premultiplied(0, 0.5) + 0.5 * glm::dvec4(background), 1e-6);
}

// Bavoil & Myers: n copies of the average fragment, composited exactly.
TEST(WeightedAverage, EqualsItsFormulaAndIsExactForOneLayer) {
    const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
    for (const int n : {1, 2, 5, 16}) {
        glm::dvec4 sum(0.0);
        for (int i = 0; i < n; ++i) sum += premultiplied(i, 0.5);
        const double t = std::pow(1.0 - sum.a / n, n);
        const glm::dvec4 expected =
            glm::dvec4(glm::dvec3(sum) / sum.a * (1.0 - t), 1.0 - t) + t * glm::dvec4(background);
        for (const char* order : {"b2f", "f2b"}) {
            const RenderResult r = renderPlanes(planes(n, order), "weighted-average", background);
            expectWithin(r.image, expected, 1e-6, "n=" + std::to_string(n) + " " + order);
        }
        if (n == 1) {
            EXPECT_LE(
                glm::length(expected - (premultiplied(0, 0.5) + 0.5 * glm::dvec4(background))),
                1e-12);
        }
    }
    const glm::vec4 same = compositing::weightedAverage(glm::vec4(0.6f, 0.3f, 0.0f, 1.5f), 3,
                                                        glm::vec4(0.0f, 0.0f, 1.0f, 1.0f));
    // Three layers of colour (0.4, 0.2, 0) and alpha 0.5: exactly their over composite.
    EXPECT_NEAR(same.r, 0.4 * 0.875, 1e-6);
    EXPECT_NEAR(same.b, 0.125, 1e-6);
    EXPECT_NEAR(same.a, 1.0, 1e-6);
}

// Moment-based OIT: one layer is exact whatever the moments and their storage (the resolve
// normalizes the colour to the exact coverage), and the coverage is exact over any number of
// layers; a pixel whose total alpha is below 0.1 % keeps what is behind, as the paper's resolve
// discards it.
TEST(Mboit, OneLayerIsExactAndTheCoverageAlways) {
    const glm::vec4 background(0.1f, 0.2f, 0.3f, 1.0f);
    for (const char* moments : {"power4", "power6", "power8", "trig2", "trig3", "trig4"})
        for (const char* storage : {"float32", "half", "unorm16"}) {
            const StrategyOptions o{{"mboit-moments", moments}, {"mboit-storage", storage}};
            const std::string what = std::string(moments) + " " + storage;
            const RenderResult one = renderPlanes(planes(1, "b2f"), "mboit", background, o);
            expectWithin(one.image, premultiplied(0, 0.5) + 0.5 * glm::dvec4(background), 1e-5,
                         what);
            const RenderResult six = renderPlanes(planes(6, "f2b"), "mboit", background, o);
            const double t = std::pow(0.5, 6);
            for (const glm::vec4& c : six.image.color)
                ASSERT_NEAR(c.a, 1.0 - t + t * background.a, 1e-5) << what;
            EXPECT_EQ(six.stats.report.counter("nonfinite_fragments"), 0.0) << what;
        }
    const RenderResult faint =
        renderPlanes("n=1,alpha=0.0009,width=32,height=32", "mboit", background);
    expectWithin(faint.image, glm::dvec4(background), 0.0, "alpha 0.0009");
}

// MLAB in depth buckets: one bucket is MLAB, bit for bit; with as many layers a bucket as
// planes it is exact in either order, and the planes spread over the buckets.
TEST(MlabBucket, OneBucketIsMlabAndEnoughLayersAreExact) {
    for (const char* order : {"b2f", "f2b"})
        for (const int n : {1, 3}) {
            const std::string what = std::string(order) + " N=" + std::to_string(n);
            const RenderResult bucket =
                renderPlanes(planes(8, order), "mlab-bucket", glm::vec4(0.0f),
                             {{"mlab-buckets", "1"}, {"mlab-bucket-layers", std::to_string(n)}});
            const RenderResult mlab = renderPlanes(planes(8, order), "mlab", glm::vec4(0.0f),
                                                   {{"mlab-layers", std::to_string(n)}});
            EXPECT_EQ(bucket.image.color, mlab.image.color) << what;
        }
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r = renderPlanes(planes(8, order), "mlab-bucket", glm::vec4(0.0f),
                                            {{"mlab-buckets", "4"}, {"mlab-bucket-layers", "8"}});
        expectWithin(r.image, closedFormOver(8, 0.5), 1e-6, order);
        EXPECT_EQ(r.stats.report.counter("merged_fragments"), 0.0) << order;
        EXPECT_EQ(r.stats.bytesPerPixel, 32.0 + 4 * (28.0 * 9 + 1.0)) << order;
    }
}

// Memory per pixel: 32 B of TileTargets, b_0 in 4 B, 2n moments in 4 B or 2 B, 16 B of colour.
TEST(Mboit, BytesPerPixelAreItsBuffers) {
    const auto bytes = [](const char* moments, const char* storage) {
        return renderPlanes(planes(2, "b2f"), "mboit", glm::vec4(0.0f),
                            {{"mboit-moments", moments}, {"mboit-storage", storage}})
            .stats.bytesPerPixel;
    };
    EXPECT_EQ(bytes("power4", "float32"), 32.0 + 4.0 + 4 * 4.0 + 16.0);
    EXPECT_EQ(bytes("power8", "half"), 32.0 + 4.0 + 8 * 2.0 + 16.0);
    EXPECT_EQ(bytes("trig3", "unorm16"), 32.0 + 4.0 + 6 * 2.0 + 16.0);
}

// The depth the moments see: the logarithm of the view distance across the scene's range
// under a perspective projection (window depth f (d - n) / ((f - n) d) at distance d), the
// camera's planes where the frame has no range; the distance itself under an orthographic one.
TEST(Mboit, WarpsDepthAcrossTheScenesRange) {
    MomentStrategy s{StrategyOptions{}};
    FrameSettings f;
    f.width = f.height = 8;
    f.projection = {ProjectionDepth::Kind::Perspective, 0.1, 1000.0};
    const auto window = [](double d) { return float(1000.0 * (d - 0.1) / (999.9 * d)); };
    s.beginFrame(f);
    EXPECT_NEAR(s.warp(0.0f), -1.0f, 1e-6f);
    EXPECT_NEAR(s.warp(window(10.0)), 0.0f, 1e-5f);
    EXPECT_NEAR(s.warp(window(1.0)), -0.5f, 1e-5f);
    EXPECT_NEAR(s.warp(1.0f), 1.0f, 1e-6f);
    f.nearestDistance = 2.0;
    f.farthestDistance = 8.0;
    s.beginFrame(f);
    EXPECT_NEAR(s.warp(window(2.0)), -1.0f, 1e-5f);
    EXPECT_NEAR(s.warp(window(4.0)), 0.0f, 1e-5f);
    EXPECT_NEAR(s.warp(window(8.0)), 1.0f, 1e-5f);
    EXPECT_EQ(s.warp(window(1.0)), -1.0f);
    EXPECT_EQ(s.warp(NAN), -1.0f);
    // An infinite far plane: window depth 1 - n / d.
    f.projection = {ProjectionDepth::Kind::Perspective, 0.1, INFINITY};
    s.beginFrame(f);
    EXPECT_NEAR(s.warp(float(1.0 - 0.1 / 4.0)), 0.0f, 1e-5f);
    f.projection = {ProjectionDepth::Kind::Orthographic, 0.0, 10.0};
    f.nearestDistance = 0.0;
    f.farthestDistance = 0.0;
    s.beginFrame(f);
    EXPECT_NEAR(s.warp(0.25f), -0.5f, 1e-6f);
    f.projection = {};
    s.beginFrame(f);
    EXPECT_EQ(s.warp(0.75f), 0.5f);
}

}  // namespace
}  // namespace oitref
