// The seeds' qualitative findings about the classic strategies, asserted on the catalogue
// scenes against the ground truth: where geometry sorting fails (seed 001 §2.3.1, seed 002
// §4.4-4.8), how depth peeling converges with its passes (seed 002 Fig. 4.8), how weighted
// blending depends on depth separation and on its weight function (seed 001 Fig. 4.3, 4.5),
// and that additive and multiplicative blending ignore alpha and depend on the background
// (seed 002 §4.1-4.2).
#include "app/image_comparison.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "raster/draw_order.h"
#include "reference/reference_renderer.h"

#include "tests/support/loaded_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

namespace oitref {
namespace {

using Loaded = test::LoadedScene;

struct Judged {
    RenderResult result;
    ImageComparison error;
};

Judged judge(const Loaded& l, const ReferenceResult& truth, const std::string& strategy,
             const StrategyOptions& options = {}) {
    Judged j;
    j.result =
        render(l.input(), l.scene.background, strategy, {2, ExecutionMode::TileParallel, options});
    j.error = compareImages(j.result.image, truth.image, 1e-5);
    return j;
}

ReferenceResult truthOf(const Loaded& l) {
    return renderReference(l.input(), l.scene.background, {2, false, std::nullopt});
}

std::uint64_t layersComposited(const Image& image) {
    return std::accumulate(image.transparentCount.begin(), image.transparentCount.end(),
                           std::uint64_t{0});
}

// Seed 002 §4.4, §4.5, §4.8: intersecting objects, a cycle of triangles and a half-moon whose
// box centre lies in front of the sphere it wraps: no order of whole objects is right.
TEST(ClassicFindings, ObjectSortingFailsWhereObjectsInterleaveInDepth) {
    for (const char* scene : {"cyclic-triangles", "intersecting", "half-moon"}) {
        const Loaded l(scene, 160);
        const ReferenceResult truth = truthOf(l);
        const Judged j = judge(l, truth, "sorted-object");
        EXPECT_GT(j.error.maxAbs, 0.1) << scene;
        EXPECT_GT(j.error.shareOver8Bit, 0.005) << scene;
    }
}

// Seed 002 §4.8 (Fig. 4.10b): with depth write on, the half-moon's far half, drawn after the
// sphere in front of it, fails the depth test: a part is missing, not only mis-blended.
TEST(ClassicFindings, DepthSortedModeLosesTheHalfMoonsFarPart) {
    const Loaded l("half-moon", 160);
    const ReferenceResult truth = truthOf(l);
    const Judged plain = judge(l, truth, "sorted-object");
    const Judged zwrite = judge(l, truth, "sorted-object-zwrite");
    EXPECT_EQ(layersComposited(plain.result.image), layersComposited(truth.image));
    EXPECT_LT(layersComposited(zwrite.result.image), layersComposited(truth.image));
    EXPECT_GT(zwrite.error.meanAbs, plain.error.meanAbs);
}

// Seed 002 §4.6 (Fig. 4.6-4.7): two-sided objects overlap themselves; with depth write on,
// every back face drawn after its front face is lost (without it they are blended in the wrong
// order instead, an error of about the same size).
TEST(ClassicFindings, DepthSortedModeLosesSelfOverlappingLayers) {
    const Loaded l("three-objects:two_sided=true", 160);
    const ReferenceResult truth = truthOf(l);
    const Judged plain = judge(l, truth, "sorted-object");
    const Judged zwrite = judge(l, truth, "sorted-object-zwrite");
    EXPECT_EQ(layersComposited(plain.result.image), layersComposited(truth.image));
    EXPECT_LT(double(layersComposited(zwrite.result.image)),
              0.8 * double(layersComposited(truth.image)));
    EXPECT_GT(zwrite.error.shareOver8Bit, 0.05);
}

// Seed 000 §2.3: sorting finer (triangles) repairs what object sorting gets wrong inside and
// between objects, but no triangle order resolves a cycle.
TEST(ClassicFindings, TriangleSortingIsBetterButNotExact) {
    for (const char* scene : {"intersecting", "three-objects:two_sided=true", "wide"}) {
        const Loaded l(scene, 160);
        const ReferenceResult truth = truthOf(l);
        EXPECT_LT(judge(l, truth, "sorted-triangle").error.meanAbs,
                  0.75 * judge(l, truth, "sorted-object").error.meanAbs)
            << scene;
    }
    const Loaded cyclic("cyclic-triangles", 160);
    EXPECT_GT(judge(cyclic, truthOf(cyclic), "sorted-triangle").error.maxAbs, 0.1);
}

// Seed 002 Fig. 4.8: each pass adds a layer; the error falls with every pass and is gone once
// the passes reach the scene's depth complexity. Dual peeling gets there in about half.
TEST(ClassicFindings, PeelingConvergesToExactAtTheDepthComplexity) {
    const Loaded l("three-objects", 160);
    const ReferenceResult truth = truthOf(l);
    const std::uint32_t deepest =
        *std::max_element(truth.image.transparentCount.begin(), truth.image.transparentCount.end());
    ASSERT_GE(deepest, 3u);
    double previous = 1e9;
    for (int k = 1; k <= int(deepest); ++k) {
        const StrategyOptions o{{"peel-layers", std::to_string(k)}};
        const Judged j = judge(l, truth, "peel", o);
        EXPECT_LT(j.error.meanAbs, previous) << "K = " << k;
        previous = j.error.meanAbs;
        if (k == 1) {
            EXPECT_GT(j.error.maxAbs, 0.1);
        }
        if (k == int(deepest)) {
            EXPECT_EQ(j.error.pixelsOverTolerance, 0u) << "K = depth complexity " << k;
            EXPECT_EQ(j.result.stats.report.counter("transparent_passes_frame"), k);
        }
    }
    const StrategyOptions o{{"peel-layers", std::to_string(int(deepest))}};
    const Judged dual = judge(l, truth, "dual-peel", o);
    EXPECT_EQ(dual.error.pixelsOverTolerance, 0u);
    EXPECT_EQ(dual.result.stats.report.counter("transparent_passes_frame"),
              (int(deepest) + 1) / 2 + 1);
}

// Seed 001 Fig. 4.3: the farther the smoke is from the ball behind it, the more weight a gives
// the smoke over the ball, and the greyer the pixel: the error at the ball's centre grows with
// the depth separation (from 1.6 m on; below, the weights are nearly equal and the error comes
// from the averaging itself).
TEST(ClassicFindings, WeightedBlendingErrorGrowsWithDepthSeparation) {
    double previous = 0;
    for (const char* z : {"-4", "-3", "-2", "-1"}) {
        const Loaded l(std::string("particles:smoke_z=") + z, 64);
        const ReferenceResult truth = truthOf(l);
        const Judged j = judge(l, truth, "wboit");
        const glm::vec4 got = j.result.image.at(32, 32), want = truth.image.at(32, 32);
        const double error = std::abs(double(got.g) - double(want.g));
        EXPECT_GT(error, previous) << "smoke_z " << z;
        EXPECT_GT(got.g, want.g) << "smoke_z " << z << ": the grey smoke should get too much";
        previous = error;
    }
}

// Seed 001 Fig. 4.5: the same scene with different weight functions gives visibly different
// errors; at ~2 m b, c and d are clamped flat (a plain average) while a still falls off.
// (The seed shows this as images, so the size of the difference here is this scene's.)
TEST(ClassicFindings, WeightedBlendingDependsOnTheWeightFunction) {
    const Loaded l("three-meshes-pan", 160);
    const ReferenceResult truth = truthOf(l);
    double best = 1e9, worst = 0;
    for (const std::string_view w : findStrategyOption("wboit-weight")->choices) {
        StrategyOptions o;
        o.set("wboit-weight", w);
        const double e = judge(l, truth, "wboit", o).error.meanAbs;
        best = std::min(best, e);
        worst = std::max(worst, e);
    }
    EXPECT_GT(worst, 1.4 * best);  // measured at 160x90: 1.5x between eq10 and b, c, d
}

// Seed 001 Fig. 4.1: panning 5 degrees a frame, per-object sorting flips the middle bunny's
// place in the order between two frames and its error jumps there; weighted blending changes
// smoothly, the exact strategies not at all (their error is rounding and edge pixels).
TEST(ClassicFindings, ObjectSortingPopsOnThePan) {
    const Loaded l("three-meshes-pan", 320);
    // The cause: the order sorted-object draws the three bunnies in changes between frames 3
    // and 4, and again between 7 and 8 (the scene is built for that).
    std::vector<std::vector<std::size_t>> orders;
    for (int f = 0; f < l.scene.frameCount(); ++f) {
        const FrameInput in = frameInput(l.scene, f, l.draws);
        std::vector<std::size_t> order(in.draws.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::vector<float> key;
        for (const Draw& d : in.draws) {
            glm::vec3 lo(1e30f), hi(-1e30f);
            for (const glm::vec3& p : d.mesh->positions) {
                const glm::vec3 w(d.worldFromObject * glm::vec4(p, 1.0f));
                lo = glm::min(lo, w);
                hi = glm::max(hi, w);
            }
            key.push_back(drawOrderDepth(in.view.clipFromWorld(), 0.5f * (lo + hi)));
        }
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return key[a] > key[b]; });
        orders.push_back(order);
    }
    for (int f = 1; f < l.scene.frameCount(); ++f) {
        EXPECT_EQ(orders[f] != orders[f - 1], f == 4 || f == 8)
            << "frames " << f - 1 << " and " << f;
    }
    const auto popping = [&](const char* id) {
        double most = 0, previous = -1;
        for (int f = 0; f < l.scene.frameCount(); ++f) {
            const FrameInput in = frameInput(l.scene, f, l.draws);
            const ReferenceResult truth =
                renderReference(in, l.scene.background, {2, false, std::nullopt});
            const RenderResult r = render(in, l.scene.background, id, {2});
            const double e = compareImages(r.image, truth.image, 1e-5).meanAbs;
            if (previous >= 0) most = std::max(most, std::abs(e - previous));
            previous = e;
        }
        return most;
    };
    const double sorted = popping("sorted-object"), weighted = popping("wboit");
    const double exact = popping("peel");
    std::cout << "[ measured ] popping max on three-meshes-pan: sorted-object " << sorted
              << ", wboit " << weighted << ", peel " << exact << "\n";
    EXPECT_GT(sorted, 5.0 * weighted);
    EXPECT_LT(exact, 1e-6);
}

// Seed 002 §4.2: lowering alpha from 0.5 to 0.3 changes over blending but leaves additive and
// multiplicative blending exactly as they were: they use only the colour channels.
TEST(ClassicFindings, AdditiveAndMultiplicativeIgnoreAlpha) {
    const Loaded half("three-objects:alpha=0.5", 128), low("three-objects:alpha=0.3", 128);
    const auto rgb = [](const Image& image) {
        std::vector<glm::vec3> c;
        for (const glm::vec4& p : image.color) c.emplace_back(p);
        return c;
    };
    for (const char* id : {"additive", "multiplicative"}) {
        const RenderResult a = render(half.input(), half.scene.background, id, {2});
        const RenderResult b = render(low.input(), low.scene.background, id, {2});
        // Colour bit for bit; coverage 1 - (1 - a_d)(1 - a_s) over the opaque white background
        // is 1 up to rounding.
        EXPECT_EQ(rgb(a.image), rgb(b.image)) << id;
        for (std::size_t i = 0; i < a.image.color.size(); ++i)
            ASSERT_NEAR(a.image.color[i].a, b.image.color[i].a, 1e-6) << id;
    }
    const RenderResult a = render(half.input(), half.scene.background, "blend-unsorted", {2});
    const RenderResult b = render(low.input(), low.scene.background, "blend-unsorted", {2});
    EXPECT_NE(a.image.color, b.image.color);
}

// Seed 002 §4.1 (Fig. 4.1b, c, h, i): additive blending over a white background is white
// wherever only transparent surfaces cover it, multiplicative over black is black there; the
// opaque bunny is not blended with the background, and black (additive) or white
// (multiplicative) backgrounds leave the transparent colours visible.
TEST(ClassicFindings, AdditiveAndMultiplicativeDependOnTheBackground) {
    const auto check = [](const char* id, const char* background, float expected, bool equal) {
        const Loaded l(std::string("three-objects:background=") + background, 128);
        const RenderResult r = render(l.input(), l.scene.background, id, {2});
        const RenderResult opaque = render(l.input(), l.scene.background, "opaque", {2});
        int overBackground = 0, matching = 0;
        for (std::size_t i = 0; i < r.image.color.size(); ++i) {
            const bool noOpaque = r.image.depth[i] >= 1.0f;
            if (noOpaque && r.image.transparentCount[i] > 0) {
                ++overBackground;
                const glm::vec4 c = r.image.color[i];
                matching += c.r == expected && c.g == expected && c.b == expected;
            }
            if (!noOpaque && r.image.transparentCount[i] == 0) {
                ASSERT_EQ(r.image.color[i], opaque.image.color[i]) << id << " opaque pixel " << i;
            }
        }
        ASSERT_GT(overBackground, 100) << id;
        if (equal)
            EXPECT_EQ(matching, overBackground) << id << " over " << background;
        else
            EXPECT_LT(matching, overBackground / 10) << id << " over " << background;
    };
    check("additive", "[1,1,1,1]", 1.0f, true);
    check("additive", "[0,0,0,1]", 1.0f, false);
    check("multiplicative", "[0,0,0,1]", 0.0f, true);
    check("multiplicative", "[1,1,1,1]", 0.0f, false);
}

// Seed 002 §5.1 (deep, occluded): an opaque triangle in front of everything. The blending
// strategies test transparent fragments against the opaque depth before the material runs
// (early Z), so nothing behind the triangle is shaded: every strategy shades exactly the
// opaque pass's fragments and gives the opaque image (what seed 002's GPU could not show).
TEST(ClassicFindings, FragmentsBehindTheOpaqueTriangleCostNothing) {
    const Loaded l("deep-occluded", 128);
    const RenderResult opaque = render(l.input(), l.scene.background, "opaque", {2});
    for (const char* id :
         {"blend-unsorted", "additive", "multiplicative", "sorted-object", "sorted-object-zwrite",
          "sorted-triangle", "wboit", "wboit-prepass", "peel", "dual-peel"}) {
        const RenderResult r = render(l.input(), l.scene.background, id, {2});
        EXPECT_EQ(r.stats.raster.depthPassed, opaque.stats.raster.depthPassed) << id;
        EXPECT_EQ(r.image.color, opaque.image.color) << id;
    }
}

}  // namespace
}  // namespace oitref
