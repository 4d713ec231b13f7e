// The A-buffer family against the ground truth beyond the verdict every strategy gets in
// registry_validation_test.cpp: light culling changes no pixel, and the early-termination
// variants stay within the bound their saturation threshold implies, at two thresholds
// (oit/README.md "Early termination").
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"
#include "shading/light_grid.h"

#include "tests/support/loaded_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>

namespace oitref {
namespace {

using Loaded = test::LoadedScene;

struct Error {
    double maxAbs = 0;      // over every pixel
    int ambiguousOver = 0;  // edge-ambiguous pixels over the tolerance (counted in maxAbs too)
};

Error compare(const Image& image, const ReferenceResult& truth, double tolerance) {
    Error e;
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        const glm::vec4 d = glm::abs(image.color[i] - truth.image.color[i]);
        const double m = std::max({d.r, d.g, d.b, d.a});
        if (truth.edgeAmbiguous[i]) e.ambiguousOver += m > tolerance ? 1 : 0;
        e.maxAbs = std::max(e.maxAbs, m);
    }
    return e;
}

// The light grid (seed 000 §4.3) leaves out only lights that contribute exactly zero and
// visits the rest in the order of the full light loop, so the shade-compositing pass gives the
// same bits with it as without it, for both builders, any cell size and with depth slices; and the
// ground truth, which always lights with every light, still holds.
TEST(LightGrid, CullingChangesNoPixel) {
    const Loaded l("many-lights:lights=300,width=160,height=120");
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    Image all;
    for (const char* id : {"presort-lf", "ppll-postsort", "presort-lf*"}) {
        Renderer plain(RenderOptions{2});
        plain.render(l.input(), l.scene.background, id, all);
        for (const LightCulling culling : {LightCulling::Raster, LightCulling::Analytic})
            for (const auto& [cell, slices] : {std::pair{8, 0}, {16, 0}, {32, 0}, {16, 16}}) {
                RenderOptions options{2};
                options.lightGrid = {culling, cell, slices};
                Renderer renderer(options);
                Image culled;
                const RenderStats stats =
                    renderer.render(l.input(), l.scene.background, id, culled);
                const std::string what =
                    std::string(id) + ", " + std::string(lightCullingName(culling)) + ", cell " +
                    std::to_string(cell) + ", slices " + std::to_string(slices);
                EXPECT_EQ(culled.color, all.color) << what;
                EXPECT_LT(stats.lightGrid.meanLightsPerCell, 0.5 * 300) << what;
                EXPECT_EQ(stats.lightGrid.layers, int((stats.lightGrid.gridLights + 31) / 32));
                if (std::string(id) != "presort-lf*") {
                    EXPECT_LE(compare(culled, truth, 1e-5).maxAbs, 1e-5) << what;
                }
                std::cout << "[ measured ] " << what << ": " << stats.lightGrid.gridLights
                          << " of 300 lights numbered, " << stats.lightGrid.meanLightsPerCell
                          << " per cell on average, at most " << stats.lightGrid.maxLightsPerCell
                          << ", " << stats.lightGrid.meanLightsPerSlice << " per slice\n";
            }
    }
}

// A record holds its surface only where the surface varies over the triangle (oit/README.md
// "Memory"): the others are shaded at resolve from their material. Lists that interleave both
// kinds, in both orders, still match the ground truth, and the counters say which fragments
// wrote a surface.
TEST(ABufferRecords, UniformAndVaryingSurfacesShareAList) {
    for (const char* order : {"b2f", "f2b"}) {
        Loaded l(std::string("planes:n=6,alpha=0.4,width=48,height=40,order=") + order);
        Scene& scene = l.scene;
        LambertMaterial lit;
        lit.name = "lit";
        lit.color = {0.2f, 0.7f, 0.4f};
        lit.alpha.value = 0.6f;
        lit.cull = CullMode::None;
        UnlitMaterial lens = std::get<UnlitMaterial>(scene.materials[0]);
        lens.name = "lens";
        lens.color = {0.9f, 0.3f, 0.1f};
        lens.alpha = {AlphaProgram::Kind::ScreenLens, 0.3f};
        lens.alpha.lensCenter = {20.0f, 18.0f};
        lens.alpha.lensRadius = 12.0f;
        lens.alpha.lensAlpha = 0.8f;
        const auto litIndex = std::uint32_t(scene.materials.size());
        scene.materials.push_back(lit);
        scene.materials.push_back(lens);
        ASSERT_EQ(scene.objects.size(), 6u);
        // Each plane has its own unlit material (uniform); turn planes 1, 2, 4, 5 lit or lens.
        for (std::size_t i = 0; i < scene.objects.size(); ++i)
            if (i % 3 != 0) scene.objects[i].material = litIndex + std::uint32_t(i % 3 - 1);
        scene.lights.ambient = glm::vec3(0.25f);
        scene.lights.points.push_back({glm::vec3(0.3f, 0.5f, -2.0f), glm::vec3(1.0f), 2.0f});
        l.draws = scene.draws();
        const ReferenceResult truth = renderReference(l.input(), scene.background, {});
        Renderer renderer(RenderOptions{2});
        Image image;
        const double pixels = 48.0 * 40.0;
        for (const char* id : {"ppll-postsort", "ppll-postmerge16", "presort-lf",
                               "presort-lf-merge2", "presort-lf-bp", "presort-cs"}) {
            const RenderStats stats = renderer.render(l.input(), scene.background, id, image);
            EXPECT_LE(compare(image, truth, 1e-5).maxAbs, 1e-5) << order << ", " << id;
            const StrategyReport& r = stats.report;
            EXPECT_EQ(r.counter("stored"), 6 * pixels) << order << ", " << id;
            EXPECT_EQ(r.counter("surfaces_stored"), 4 * pixels) << order << ", " << id;
            EXPECT_EQ(r.counter("pool_bytes_written"), 6 * pixels * 16 + 4 * pixels * 56)
                << order << ", " << id;
        }
    }
}

// Early termination drops only what lies behind a saturated front: the resolve meets every
// fragment in front of the point where the accumulated opacity reaches the threshold t, so
// the two images differ only in what is composited behind it, weighted by a transmittance of
// at most 1 - t. Both tails are premultiplied colours in [0, C], with C the largest colour
// channel of any surface or the background (1 for these unlit scenes): |error| <= (1 - t) C.
class EarlyTermination : public testing::TestWithParam<const char*> {};

TEST_P(EarlyTermination, StaysWithinTheSaturationBound) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    for (const char* threshold : {"0.9", "0.98"}) {
        const StrategyOptions options{{"saturation", threshold}};
        const double saturation = std::stod(threshold);
        Renderer renderer(RenderOptions{2, ExecutionMode::TileParallel, options});
        Image image;
        for (const char* id : {"presort-lf*", "presort-lf-merge2*", "presort-cs*"}) {
            const RenderStats stats = renderer.render(l.input(), l.scene.background, id, image);
            const Error e = compare(image, truth, 1e-5);
            EXPECT_EQ(stats.report.counter("dropped_overflow"), 0.0) << GetParam() << ", " << id;
            // The float composite against the double one adds its rounding.
            EXPECT_LE(e.maxAbs, (1.0 - saturation) + 1e-5) << GetParam() << ", " << id;
            std::cout << "[ measured ] " << GetParam() << " " << id << " at " << saturation
                      << ": max abs " << e.maxAbs << " (bound " << 1.0 - saturation << "), "
                      << stats.report.counter("rejected_saturation")
                      << " fragments rejected by saturation\n";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(UnlitScenes, EarlyTermination,
                         testing::Values("planes:n=40,alpha=0.5,order=f2b",
                                         "planes:n=40,alpha=0.8,order=b2f",
                                         "planes:n=200,alpha=0.05,order=f2b",
                                         "soup:count=2000,alpha_min=0.3,alpha_max=0.9",
                                         "cyclic-triangles"),
                         test::SceneSpecName());

}  // namespace
}  // namespace oitref
