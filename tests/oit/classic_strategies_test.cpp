// The sorting, weighted-blending and peeling strategies on the planes scene, whose exact answer
// has a closed form: sorting repairs any submission order, peeling K layers shows the K nearest
// quads, weighted blending gives its weighted average (McGuire & Bavoil 2013, eq. 6) computed
// here in double precision from the seed's weight formula.
#include "oit/compositing.h"
#include "oit/registry.h"
#include "oit/wboit_weights.h"
#include "raster/draw_order.h"
#include "shading/formats.h"
#include "tests/support/planes.h"
#include "tests/support/uniform_scenes.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

namespace oitref {
namespace {

using test::closedFormOver;
using test::expectWithin;
using test::planeColor;
using test::planeNdcDepth;
using test::renderPlanes;

TEST(DrawOrder, DepthKeyIsNdcDepthAndBehindTheCameraIsNearest) {
    const glm::mat4 identity(1.0f);
    EXPECT_FLOAT_EQ(drawOrderDepth(identity, {0.3f, -0.2f, 0.25f}), 0.25f);
    const glm::mat4 persp = glm::perspective(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
    const float near = drawOrderDepth(persp, {0, 0, -1}), far = drawOrderDepth(persp, {0, 0, -10});
    EXPECT_LT(near, far);
    EXPECT_EQ(drawOrderDepth(persp, {0, 0, 1}), -INFINITY);  // behind the eye
}

TEST(DrawOrder, SortsBackToFrontAndKeepsSubmissionOrderOnTies) {
    Mesh quad;
    quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    // Draws at NDC depth 0.1, 0.5, 0.1 (identity camera): the farthest first, then the two at
    // 0.1 in submission order, each draw's triangles together.
    const std::vector<Draw> draws = {{&quad, glm::translate(glm::mat4(1.0f), {0, 0, 0.1f}), 0, 0},
                                     {&quad, glm::translate(glm::mat4(1.0f), {0, 0, 0.5f}), 0, 1},
                                     {&quad, glm::translate(glm::mat4(1.0f), {0, 0, 0.1f}), 0, 2}};
    std::vector<SetupTriangle> triangles(6);
    for (std::uint32_t i = 0; i < 6; ++i) {
        triangles[i].drawIndex = i / 2;
        triangles[i].primitiveIndex = i % 2;
    }
    View view;
    std::vector<std::uint32_t> order;
    sortDrawOrder(DrawOrder::ObjectsBackToFront, draws, view, triangles, order);
    EXPECT_EQ(order, (std::vector<std::uint32_t>{2, 3, 0, 1, 4, 5}));
    sortDrawOrder(DrawOrder::Submission, draws, view, triangles, order);
    EXPECT_TRUE(order.empty());
    // Per triangle: the two triangles of one quad have different centroids only in x and y;
    // tilt the quad so that triangle 1 (upper left) lies farther than triangle 0.
    const std::vector<Draw> tilted = {
        {&quad, glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(1, 0, 0)), 0, 0}};
    triangles.resize(2);
    sortDrawOrder(DrawOrder::TrianglesBackToFront, tilted, view, triangles, order);
    const auto depthOf = [&](std::uint32_t p) {
        glm::vec3 c(0.0f);
        for (int k = 0; k < 3; ++k) c += quad.positions[quad.indices[3 * p + k]] / 3.0f;
        return drawOrderDepth(glm::mat4(1.0f),
                              glm::vec3(tilted[0].worldFromObject * glm::vec4(c, 1)));
    };
    ASSERT_NE(depthOf(0), depthOf(1));
    EXPECT_EQ(order[0], depthOf(0) > depthOf(1) ? 0u : 1u);
}

// Sorting is what blend-unsorted lacks: drawn front to back, the sorted strategies draw the
// quads back to front and give the b2f image bit for bit.
TEST(SortedBlend, PlanesInAnyOrderGiveTheBackToFrontImage) {
    const RenderResult b2f =
        renderPlanes("n=16,alpha=0.5,order=b2f,width=64,height=64", "blend-unsorted");
    for (const char* id : {"sorted-object", "sorted-object-zwrite", "sorted-triangle"}) {
        const RenderResult f2b = renderPlanes("n=16,alpha=0.5,order=f2b,width=64,height=64", id);
        EXPECT_EQ(f2b.image.color, b2f.image.color) << id;
        expectWithin(f2b.image, closedFormOver(16, 0.5), 1e-6, id);
    }
}

// With depth write on, a transparent quad drawn first hides the ones behind it: the f2b
// submission order (blend-unsorted with depth write) is what sorting prevents. Here: sorted,
// so nothing is lost; the per-pixel stored count shows every quad blended.
TEST(SortedBlend, DepthWriteKeepsEverySortedLayer) {
    const RenderResult r =
        renderPlanes("n=8,alpha=0.5,order=f2b,width=16,height=16", "sorted-object-zwrite");
    for (const std::uint32_t c : r.image.transparentCount) ASSERT_EQ(c, 8u);
}

// Seed 001 Fig. 3.3's weight a, written again from the figure.
double weightA(double viewDepth, double alpha) {
    const double z = std::abs(viewDepth);
    const double wz = 100.0 / (std::pow(z / 5.0, 2) + std::pow(z / 200.0, 6));
    return std::clamp(wz, 0.01, 3000.0) + std::pow(alpha + 0.01, 4);
}

TEST(Wboit, WeightFunctionsAtHandPickedPoints) {
    using wboit::weight;
    // a at 5 m: 100 / (1 + 40^-6) plus (0.5 + 0.01)^4.
    EXPECT_NEAR(weight(WboitWeight::A, 5.0f, 0.5f, 0.5f), 100.0 + std::pow(0.51, 4), 1e-3);
    // Every depth term clamps at 3000 near the camera and at 0.01 far away.
    EXPECT_NEAR(weight(WboitWeight::B, 0.0f, 0.0f, 0.0f), 3000.0 + 1e-8, 1e-3);
    EXPECT_NEAR(weight(WboitWeight::C, 200.0f, 0.5f, 1.0f), 100.0 + std::pow(1.01, 4), 1e-3);
    EXPECT_NEAR(weight(WboitWeight::C, 1e4f, 0.5f, 0.0f), 0.01, 1e-6);
    // d reaches ~1536 at window depth 0.992 (seed 001's plotted range) and 0.01 at 1.
    EXPECT_NEAR(weight(WboitWeight::D, 1.0f, 0.992f, 0.0f), 3e9 * std::pow(0.008, 3), 0.5);
    EXPECT_NEAR(weight(WboitWeight::D, 1.0f, 1.0f, 0.0f), 0.01, 1e-6);
    // McGuire & Bavoil multiply by alpha.
    EXPECT_NEAR(weight(WboitWeight::Eq7, 0.0f, 0.0f, 0.5f), 1500.0, 1e-3);
    EXPECT_NEAR(weight(WboitWeight::Eq8, 10.0f, 0.0f, 0.5f), 0.5 * 10.0 / (1e-5 + 1.0 + 1.5625e-8),
                1e-3);
    EXPECT_NEAR(weight(WboitWeight::Eq9, 200.0f, 0.0f, 1.0f), 0.03 / (1e-5 + 1.0), 1e-4);
    EXPECT_NEAR(weight(WboitWeight::Eq10, 0.0f, 0.5f, 0.25f), 0.25 * 3e3 * 0.125, 1e-3);
    for (const auto w : {WboitWeight::A, WboitWeight::Eq7, WboitWeight::D, WboitWeight::Eq10})
        EXPECT_EQ(wboit::parseWeight(wboit::weightName(w)), w);
    EXPECT_FALSE(wboit::parseWeight("e"));
}

TEST(Wboit, OneLayerIsExactOver) {
    const RenderResult r = renderPlanes("n=1,alpha=0.6,width=16,height=16", "wboit",
                                        glm::vec4(0.2f, 0.3f, 0.4f, 1.0f));
    const glm::dvec4 c = planeColor(0, 0.6);
    const glm::dvec4 layer(glm::dvec3(c) * 0.6, 0.6);
    expectWithin(r.image, layer + 0.4 * glm::dvec4(0.2, 0.3, 0.4, 1.0), 1e-6);
}

// The weighted average of planes-n in closed form, each quad weighted by weight(i).
template <class Weight> glm::dvec4 weightedPlanes(int n, double alpha, Weight weight) {
    glm::dvec4 accum(0.0);
    double revealage = 1.0;
    for (int i = 0; i < n; ++i) {
        const glm::dvec4 c = planeColor(i, alpha);
        accum += weight(i) * glm::dvec4(glm::dvec3(c) * alpha, alpha);
        revealage *= 1.0 - alpha;
    }
    return {glm::dvec3(accum) / accum.a * (1.0 - revealage), 1.0 - revealage};
}

// The planes identity camera has view depth -z_ndc and window depth 0.5 z_ndc + 0.5.
TEST(Wboit, PlanesMatchTheWeightedAverageInEitherOrder) {
    const int n = 16;
    const double alpha = 0.5;
    const glm::dvec4 expected =
        weightedPlanes(n, alpha, [&](int i) { return weightA(-planeNdcDepth(i, n), alpha); });
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r =
            renderPlanes(std::string("n=16,alpha=0.5,width=32,height=32,order=") + order, "wboit");
        expectWithin(r.image, expected, 1e-6, order);
    }
    // Not the ordered composite: the weights of a are flat (clamped) at these depths.
    EXPECT_GT(std::abs(expected.r - closedFormOver(n, alpha).r), 0.05);
}

// With the pre-pass, weight a is evaluated at the depth behind the nearest quad: quad 0 gets
// a(0) = 3000 (clamped), quad 3 of 4 a(1.35): different weights from plain wboit's.
TEST(Wboit, PrepassWeightsByDepthBehindTheNearestLayer) {
    const int n = 4;
    const auto relative = [&](int i) {
        return weightA(planeNdcDepth(i, n) - planeNdcDepth(0, n), 0.5);
    };
    const RenderResult r = renderPlanes("n=4,alpha=0.5,width=16,height=16", "wboit-prepass");
    expectWithin(r.image, weightedPlanes(n, 0.5, relative), 1e-6);
    const RenderResult plain = renderPlanes("n=4,alpha=0.5,width=16,height=16", "wboit");
    EXPECT_GT(test::maxErrorTo(plain.image, weightedPlanes(n, 0.5, relative)), 1e-3);
}

// Equation (7) is not clamped at these depths: the view depth the sink interpolates for the
// unlit quads shows in every weight.
TEST(Wboit, PlanesWithEquation7ReadEachQuadsViewDepth) {
    const int n = 8;
    const auto eq7 = [&](int i) {
        const double z = std::abs(planeNdcDepth(i, n));
        return 0.5 *
               std::clamp(10.0 / (1e-5 + std::pow(z / 5, 2) + std::pow(z / 200, 6)), 1e-2, 3e3);
    };
    const StrategyOptions o{{"wboit-weight", "eq7"}};
    const RenderResult r =
        renderPlanes("n=8,alpha=0.5,width=16,height=16", "wboit", glm::vec4(0.0f), o);
    expectWithin(r.image, weightedPlanes(n, 0.5, eq7), 1e-5);
    EXPECT_GT(test::maxErrorTo(r.image, weightedPlanes(n, 0.5, [](int) { return 1.0; })), 1e-3);
}

// McGuire & Bavoil's targets: the accumulation in RGBA16F and the revealage in R8, every blend
// read, computed in float32 and stored converted. The model takes the quads in draw order with
// the conversions of shading/formats.h (tested against their definitions apart) after each; the
// float32 closed form is off by the storage's error, which the test requires to show.
TEST(Wboit, HalfAndUnorm8TargetsStoreEveryBlendConverted) {
    const int n = 6;
    const float alpha = 0.5f;
    const StrategyOptions o{{"wboit-accum-format", "rgba16f"}, {"wboit-reveal-format", "r8"}};
    for (const char* order : {"b2f", "f2b"}) {
        glm::vec4 accum(0.0f);
        float revealage = 1.0f;
        for (int k = 0; k < n; ++k) {
            const int i = std::string(order) == "b2f" ? n - 1 - k : k;
            const glm::vec4 c(glm::vec3(planeColor(i, alpha)) * alpha, alpha);
            const float z = float(planeNdcDepth(i, n));
            const float w = wboit::weight(WboitWeight::A, -z, 0.5f * z + 0.5f, alpha);
            accum = roundTrip(ColorFormat::RGBA16F, accum + c * w);
            revealage =
                roundTrip(ColorFormat::R8, glm::vec4(revealage * (1.0f - alpha), 0, 0, 1)).r;
        }
        const glm::dvec4 expected(glm::dvec3(accum) / double(accum.a) * (1.0 - revealage),
                                  1.0 - revealage);
        const RenderResult r =
            renderPlanes(std::string("n=6,alpha=0.5,width=16,height=16,order=") + order, "wboit",
                         glm::vec4(0.0f), o);
        expectWithin(r.image, expected, 1e-6, order);
        // R8 keeps 128 / 255 after the first halving (127.5 rounds to even), then halves exactly
        // down to 4 / 255: float32 reaches 1 / 64.
        EXPECT_NEAR(r.image.color[0].a, 1.0 - 4.0 / 255.0, 1e-6) << order;
        const glm::dvec4 float32 =
            weightedPlanes(n, alpha, [&](int i) { return weightA(-planeNdcDepth(i, n), alpha); });
        EXPECT_GT(test::maxErrorTo(r.image, float32), 5e-5) << order;
    }
    // The pre-pass variant stores alike: its revealage takes the same steps, and its image
    // moves off its float32 one.
    const RenderResult prepass =
        renderPlanes("n=6,alpha=0.5,width=16,height=16", "wboit-prepass", glm::vec4(0.0f), o);
    const RenderResult prepass32 =
        renderPlanes("n=6,alpha=0.5,width=16,height=16", "wboit-prepass");
    EXPECT_NEAR(prepass.image.color[0].a, 1.0 - 4.0 / 255.0, 1e-6);
    EXPECT_GT(std::abs(prepass.image.color[0].a - prepass32.image.color[0].a), 5e-5);
    // The defaults are float32: naming them gives the default run's bits.
    const RenderResult plain = renderPlanes("n=6,alpha=0.5,width=16,height=16", "wboit");
    const RenderResult named = renderPlanes(
        "n=6,alpha=0.5,width=16,height=16", "wboit", glm::vec4(0.0f),
        StrategyOptions{{"wboit-accum-format", "rgba32f"}, {"wboit-reveal-format", "r32f"}});
    EXPECT_EQ(plain.image.color, named.image.color);
}

// Two quads 5e-7 apart in window depth: one step of D24 is 6e-8, of D16 1.5e-5. In d16 both
// store the same depth, so the peeling passes see one layer: the first drawn (here the farther)
// is peeled, the other fails the depth test and then the peel test, and is lost, as on a GPU.
// In d24 and d32f both are peeled, in depth order.
TEST(Peel, NarrowDepthFormatsMergeLayersTheirDepthsCannotTellApart) {
    Scene scene = loadScene("planes:n=2,alpha=0.5,width=16,height=16");
    scene.background = glm::vec4(0.0f);
    std::vector<Draw> draws = scene.draws();
    ASSERT_EQ(draws.size(), 2u);
    ASSERT_NE(draws[0].mesh, draws[1].mesh);
    const float depth[2] = {0.300001f, 0.3f};  // the first drawn behind the second
    for (std::size_t k = 0; k < 2; ++k)
        for (Mesh& m : scene.meshes)
            if (&m == draws[k].mesh)
                for (glm::vec3& p : m.positions) p.z = depth[k];
    draws = scene.draws();
    const FrameInput input = frameInput(scene, 0, draws);
    const auto premultiplied = [&](std::size_t k) {
        const auto& m = std::get<UnlitMaterial>(scene.materials[draws[k].materialIndex]);
        return glm::dvec4(glm::dvec3(m.color) * double(m.alpha.value), m.alpha.value);
    };
    const auto peel = [&](const char* format) {
        return render(input, scene.background, "peel",
                      RenderOptions{2, ExecutionMode::TileParallel,
                                    StrategyOptions{{"depth-format", format}}});
    };
    const glm::dvec4 both = premultiplied(1) + (1.0 - premultiplied(1).a) * premultiplied(0);
    for (const char* format : {"d32f", "d24"}) {
        const RenderResult r = peel(format);
        expectWithin(r.image, both, 1e-6, format);
        EXPECT_EQ(r.stats.report.counter("transparent_passes_frame"), 3.0) << format;
    }
    const RenderResult d16 = peel("d16");
    expectWithin(d16.image, premultiplied(0), 1e-6, "d16");
    EXPECT_EQ(d16.stats.report.counter("transparent_passes_frame"), 2.0);
    EXPECT_EQ(guaranteeOf(*findStrategy("peel"), StrategyOptions{{"depth-format", "d16"}}).kind,
              ToleranceClass::Approximate);
    EXPECT_EQ(guaranteeOf(*findStrategy("peel"), StrategyOptions{}).kind, ToleranceClass::Exact);
}

TEST(Peel, UnlimitedIsExactAndRunsOneEmptyPass) {
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r =
            renderPlanes(std::string("n=16,alpha=0.5,width=64,height=64,order=") + order, "peel");
        expectWithin(r.image, closedFormOver(16, 0.5), 1e-6, order);
        EXPECT_EQ(r.stats.report.counter("transparent_passes_frame"), 17.0) << order;
        for (const std::uint32_t c : r.image.transparentCount) ASSERT_EQ(c, 16u);
    }
}

// The tile's hierarchical depth test culls a triangle only where none of its fragments is behind
// a pixel's peeled layer: unlimited peeling then peels every pixel's transparent fragments in
// front of its opaque one, as many as the exact A-buffer composites there, in the same order.
// On the row tests' scenes (a soup with opaque triangles, planes all at one depth) and on a
// stack of planes a few ulps of depth apart, some tilted, where the slack decides.
TEST(Peel, TileCullSkipsOnlyTrianglesWithNothingLeftToPeel) {
    // Each scene with the culls it must have: exactly so many, or some.
    struct Case {
        Scene scene;
        std::optional<double> exactly;
        bool some;
    };
    std::vector<Case> cases;
    std::vector<Scene> uniform = test::uniformScenes();
    cases.push_back({std::move(uniform[0]), {}, true});  // the soup
    cases.push_back({std::move(uniform[1]), 0, false});  // planes at one depth: none in front
    // Parallel planes, nearest first: pass p (from 1) culls the p - 2 planes in front of the
    // layer pass p - 1 peeled (that one ties, and is kept), both triangles of each in each of
    // the 2 tiles, over 24 layers and the empty 25th pass: 2 * 2 * (0 + 1 + ... + 23).
    cases.push_back({loadScene("planes:n=24,width=72,height=40,order=f2b"), 2 * 2 * 276, true});
    for (const float spacing : {3e-7f, 3e-6f, 3e-5f}) {
        Scene stack = loadScene("planes:n=24,width=72,height=40,order=f2b");
        for (std::size_t i = 0; i < stack.meshes.size(); ++i)
            for (glm::vec3& p : stack.meshes[i].positions)
                p.z = float(i) * spacing + float(int(i % 3) - 1) * 0.5f * spacing * p.x;
        cases.push_back({std::move(stack), {}, spacing > 1e-5f});
    }
    for (const Case& c : cases) {
        const Scene& scene = c.scene;
        const std::vector<Draw> draws = scene.draws();
        const FrameInput in = frameInput(scene, 0, draws);
        const RenderResult exact = render(in, scene.background, "presort-lf", RenderOptions{0});
        for (const int threads : {0, 2}) {
            const RenderResult peel = render(in, scene.background, "peel", RenderOptions{threads});
            EXPECT_EQ(peel.image.transparentCount, exact.image.transparentCount) << scene.name;
            const test::ImageDiff d = test::compareImage(peel.image, [&](int x, int y) {
                return glm::dvec4(exact.image.color[exact.image.index(x, y)]);
            });
            EXPECT_LE(d.maxAbs, 1e-6) << scene.name << " " << d;
            const double culled = peel.stats.report.counter("triangles_tile_culled");
            if (c.exactly) {
                EXPECT_EQ(culled, *c.exactly) << scene.name;
            }
            if (c.some) {
                EXPECT_GT(culled, 0) << scene.name;
            }
        }
    }
}

TEST(Peel, KPassesShowTheKNearestLayers) {
    for (const int k : {1, 2, 5, 16, 20}) {
        const StrategyOptions o{{"peel-layers", std::to_string(k)}};
        const RenderResult r =
            renderPlanes("n=16,alpha=0.5,width=32,height=32,order=f2b", "peel", glm::vec4(0.0f), o);
        expectWithin(r.image, closedFormOver(16, 0.5, k), 1e-6, "K=" + std::to_string(k));
        EXPECT_EQ(r.stats.report.counter("transparent_passes_frame"), std::min(k, 17));
    }
}

TEST(DualPeel, UnlimitedIsExactInHalfThePasses) {
    for (const int n : {1, 2, 7, 16}) {
        const RenderResult r = renderPlanes(
            "n=" + std::to_string(n) + ",alpha=0.5,width=32,height=32,order=b2f", "dual-peel");
        expectWithin(r.image, closedFormOver(n, 0.5), 1e-6, "n=" + std::to_string(n));
        // The range pass, then ceil(n / 2) passes of two layers each.
        EXPECT_EQ(r.stats.report.counter("transparent_passes_frame"), 1 + (n + 1) / 2);
    }
}

TEST(DualPeel, OddKPeelsKLayers) {
    // K odd on 16 quads: ceil(K/2) passes take quads 0 ... ceil(K/2)-1 in front and the
    // floor(K/2) farthest at the back; the last pass skips its back layer.
    const auto premul = [](int i) {
        const glm::dvec4 c = planeColor(i, 0.5);
        return glm::dvec4(glm::dvec3(c) * 0.5, 0.5);
    };
    for (const int k : {1, 3, 5}) {
        const StrategyOptions o{{"peel-layers", std::to_string(k)}};
        const RenderResult r =
            renderPlanes("n=16,alpha=0.5,width=16,height=16", "dual-peel", glm::vec4(0.0f), o);
        const std::string what = "K=" + std::to_string(k);
        EXPECT_EQ(r.stats.report.counter("transparent_passes_frame"), (k + 1) / 2 + 1) << what;
        for (const std::uint32_t c : r.image.transparentCount) ASSERT_EQ(c, std::uint32_t(k));
        glm::dvec4 front(0.0), back(0.0);
        for (int i = 0; i < (k + 1) / 2; ++i) front += (1.0 - front.a) * premul(i);
        for (int i = 16 - k / 2; i < 16; ++i) back += (1.0 - back.a) * premul(i);
        expectWithin(r.image, front + (1.0 - front.a) * back, 1e-6, what);
    }
}

TEST(SortedBlend, HasNoContendedMode) {
    Scene scene = loadScene("planes:n=2,width=16,height=16");
    const std::vector<Draw> draws = scene.draws();
    for (const char* id : {"sorted-object", "sorted-triangle", "wboit", "peel"})
        EXPECT_THROW(render(frameInput(scene, 0, draws), scene.background, id,
                            RenderOptions{2, ExecutionMode::Contended}),
                     std::invalid_argument)
            << id;
}

TEST(DualPeel, KLayersLoseTheMiddleOnes) {
    // K = 4 on 16 quads: two passes peel quads 0, 1 in front and 15, 14 at the back.
    const StrategyOptions o{{"peel-layers", std::to_string(4)}};
    const RenderResult r =
        renderPlanes("n=16,alpha=0.5,width=16,height=16", "dual-peel", glm::vec4(0.0f), o);
    EXPECT_EQ(r.stats.report.counter("transparent_passes_frame"), 3.0);
    const auto premul = [](int i) {
        const glm::dvec4 c = planeColor(i, 0.5);
        return glm::dvec4(glm::dvec3(c) * 0.5, 0.5);
    };
    glm::dvec4 back = premul(14) + 0.5 * premul(15);
    glm::dvec4 front = premul(0) + 0.5 * premul(1);
    expectWithin(r.image, front + (1.0 - front.a) * back, 1e-6);
}

}  // namespace
}  // namespace oitref
