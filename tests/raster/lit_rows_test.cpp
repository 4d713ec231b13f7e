// The rasterizer's lit rows give the bits of lighting one fragment at a time: lightRow
// (raster/lit_rows.h) against evaluateLighting per fragment at every Highway target, on random
// rows and lights built to break it (fragments on a light, normals away from every light, zero
// and NaN inputs, ranges that end at the fragment); and whole frames of lit scenes, where a sink
// that lets the rasterizer light its fragments in rows (shades()) must see the radiance and
// inputs that one lighting each fragment on demand sees, with AttributeRow's inputs against
// interpolateAttributes.
#include "oit/framebuffer_rows.h"
#include "raster/executor.h"
#include "raster/lit_rows.h"
#include "raster/pipeline.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace oitref {
namespace {

struct TargetGuard {
    ~TargetGuard() { useSimdTarget(""); }
};

bool sameOrNaN(float a, float b) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b) ||
           (std::isnan(a) && std::isnan(b));
}
bool sameOrNaN(const glm::vec3& a, const glm::vec3& b) {
    return sameOrNaN(a.x, b.x) && sameOrNaN(a.y, b.y) && sameOrNaN(a.z, b.z);
}

float pick(std::mt19937& rng, float lo, float hi, std::initializer_list<float> special) {
    std::uniform_int_distribution<int> which(0, int(special.size()) * 4);
    const int i = which(rng);
    if (i < int(special.size())) return special.begin()[i];
    return std::uniform_real_distribution<float>(lo, hi)(rng);
}

glm::vec3 pick3(std::mt19937& rng, float lo, float hi, std::initializer_list<float> special) {
    return {pick(rng, lo, hi, special), pick(rng, lo, hi, special), pick(rng, lo, hi, special)};
}

glm::vec3 unitOrNot(std::mt19937& rng) {
    const glm::vec3 v = pick3(rng, -1.0f, 1.0f, {0.0f});
    const float len = glm::length(v);
    return len > 0.0f && (rng() % 8 != 0) ? v / len : v;
}

LightSet randomLights(std::mt19937& rng, const glm::vec3& near) {
    LightSet lights;
    lights.ambient = pick3(rng, 0.0f, 0.2f, {0.0f});
    const int points = int(rng() % 4), spots = int(rng() % 3), directionals = int(rng() % 3);
    for (int i = 0; i < points; ++i) {
        PointLight l;
        // Now and then exactly at a fragment: the distance's floor of 1e-8.
        l.position = rng() % 5 == 0 ? near : pick3(rng, -3.0f, 3.0f, {0.0f});
        l.color = pick3(rng, 0.0f, 2.0f, {0.0f, 1.0f});
        l.intensity = pick(rng, 0.0f, 20.0f, {0.0f, 1e30f});
        l.range = pick(rng, 0.1f, 5.0f, {0.0f, 1e-20f});
        lights.points.push_back(l);
    }
    for (int i = 0; i < spots; ++i) {
        SpotLight l;
        l.position = pick3(rng, -3.0f, 3.0f, {});
        l.direction = unitOrNot(rng);
        l.color = pick3(rng, 0.0f, 2.0f, {});
        l.intensity = pick(rng, 0.0f, 20.0f, {});
        l.range = pick(rng, 0.1f, 5.0f, {0.0f});
        l.cosOuter = pick(rng, -1.0f, 0.9f, {});
        l.cosInner = pick(rng, l.cosOuter, 1.0f, {l.cosOuter});  // equal: a division by zero
        lights.spots.push_back(l);
    }
    for (int i = 0; i < directionals; ++i)
        lights.directionals.push_back({unitOrNot(rng), pick3(rng, 0.0f, 2.0f, {}), 1.0f});
    return lights;
}

Surface randomSurface(std::mt19937& rng) {
    Surface s;
    s.baseColor = pick3(rng, 0.0f, 1.0f, {0.0f, 1.0f});
    s.alpha = pick(rng, 0.0f, 1.0f, {1.0f});
    s.emissive = pick3(rng, 0.0f, 0.5f, {0.0f});
    s.normal = unitOrNot(rng);
    s.roughness = pick(rng, 0.0f, 1.0f, {0.0f, 1.0f});
    s.metallic = pick(rng, 0.0f, 1.0f, {0.0f, 1.0f});
    if (rng() % 50 == 0) s.normal.x = std::numeric_limits<float>::quiet_NaN();
    return s;
}

template <class M> M litMaterial(std::mt19937& rng) {
    M m;
    if constexpr (std::is_same_v<M, BlinnPhongMaterial>) {
        m.shininess = pick(rng, 1.0f, 200.0f, {0.0f, 1.0f});
        m.specular = pick3(rng, 0.0f, 1.0f, {0.04f});
    }
    return m;
}

template <class M> void compareRows(const std::string& target, std::mt19937& rng) {
    for (int trial = 0; trial < 300; ++trial) {
        const M material = litMaterial<M>(rng);
        const int n = int(rng() % (limits::kTileSize + 1));
        std::vector<Surface> surfaces;
        std::vector<glm::vec3> positions;
        LitRow row;
        for (int j = 0; j < n; ++j) {
            surfaces.push_back(randomSurface(rng));
            positions.push_back(pick3(rng, -2.0f, 2.0f, {0.0f}));
            row.push(surfaces.back(), positions.back());
        }
        const LightSet lights = randomLights(rng, n > 0 ? positions[0] : glm::vec3(0.0f));
        const glm::vec3 eye = rng() % 6 == 0 && n > 0 ? positions[0] : pick3(rng, -4.0f, 4.0f, {});
        RadianceRow out;
        lightRow(material, row, lights, eye, out);
        for (int j = 0; j < n; ++j) {
            const glm::vec3 expected =
                evaluateLighting(material, surfaces[j], positions[j], lights, eye);
            ASSERT_TRUE(sameOrNaN(out.at(j), expected))
                << target << " trial " << trial << " fragment " << j << " of " << n << ": got ("
                << out.at(j).x << ", " << out.at(j).y << ", " << out.at(j).z << "), expected ("
                << expected.x << ", " << expected.y << ", " << expected.z << ")";
        }
    }
}

TEST(LitRows, EveryTargetGivesEvaluateLightingsBits) {
    const TargetGuard guard;
    const std::vector<std::string> targets = simdTargets();
    ASSERT_GE(targets.size(), 2u);  // at least one vector target and the scalar emulation
    for (const std::string& target : targets) {
        useSimdTarget(target);
        std::mt19937 rng(2026);
        compareRows<LambertMaterial>(target, rng);
        compareRows<BlinnPhongMaterial>(target, rng);
        compareRows<PbrMaterial>(target, rng);
    }
}

// What a sink saw of each written fragment, per pixel (the last one).
struct Seen {
    std::uint64_t count = 0;
    glm::vec3 radiance{0.0f};
    FragmentInput input;
    float l1 = 0, l2 = 0;
    std::uint32_t triangle = 0;
};

// Takes every fragment and reads its radiance; with kRows it lets the rasterizer light those of
// surfaces whose alpha is under 0.7 (shades()), so that a row mixes both kinds.
template <bool kRows> struct RecordingSink {
    RecordingSink(std::vector<Seen>& s, int w) : seen(s), width(w) {}
    std::vector<Seen>& seen;
    int width;

    bool accepts(Opacity) const { return true; }
    bool test(int, const DepthKey&) const { return true; }
    template <class F> bool write(int, const DepthKey&, const F& f) {
        Seen& s = seen[std::size_t(f.input.pixel.y) * std::size_t(width) + f.input.pixel.x];
        ++s.count;
        s.radiance = f.radiance();
        s.input = f.input;
        s.l1 = f.l1;
        s.l2 = f.l2;
        s.triangle = f.triangle;
        return true;
    }
};
struct LightingRecordingSink : RecordingSink<true> {
    using RecordingSink<true>::RecordingSink;
    bool shades(const Surface& s) const { return s.alpha < 0.7f; }
};
static_assert(LightingSink<LightingRecordingSink> && !LightingSink<RecordingSink<false>>);

template <class Sink>
std::vector<Seen> record(const FrameInput& input, int threads, RasterCounters& counters) {
    std::vector<Seen> seen(std::size_t(input.view.width) * std::size_t(input.view.height));
    const Executor executor(threads);
    PipelineTimings timings;
    PreparedFrame frame;
    prepareFrame(input, executor, timings, frame);
    counters = runTiles(
        frame, executor,
        [&](TileWork& work) {
            Sink sink(seen, input.view.width);
            work.rasterize(sink);
        },
        timings);
    // The inputs against the scalar interpolation, with the frame's set-up triangles.
    for (const Seen& s : seen) {
        if (s.count == 0) continue;
        FragmentInput expected = s.input;
        interpolateAttributes(frame.triangles[s.triangle], s.l1, s.l2, expected);
        EXPECT_TRUE(sameOrNaN(expected.worldPosition, s.input.worldPosition) &&
                    sameOrNaN(expected.normal, s.input.normal) &&
                    sameOrNaN(expected.viewDepth, s.input.viewDepth) &&
                    sameOrNaN(expected.uv.x, s.input.uv.x) &&
                    sameOrNaN(expected.uv.y, s.input.uv.y))
            << "pixel " << s.input.pixel.x << ", " << s.input.pixel.y;
    }
    return seen;
}

// The lit scenes in Lambert (atrium), Blinn-Phong (the engine's glass), physically based
// materials (the engine's parts) and the many-lights scene, through a screen lens that changes
// the alpha within triangles and discards some fragments, at 0 and 2 threads and every target.
TEST(LitRows, RasterizerLightsAsEachFragmentWouldItself) {
    const TargetGuard guard;
    const char* const scenes[] = {"atrium", "engine:material=glass", "engine:material=pbr-parts",
                                  "many-lights"};
    std::uint64_t discarded = 0;
    for (const char* name : scenes) {
        Scene scene = loadScene(name);
        scene.camera.width = 160;
        scene.camera.height = 120;
        // Every material turns to alpha 0.1 inside a screen lens with a soft edge, so that the
        // fragments of one triangle, even of one row, differ in whether shades() takes them;
        // every other one discards those under 0.3 (in the lens and on part of its edge).
        for (std::size_t m = 0; m < scene.materials.size(); ++m)
            std::visit(
                [m](auto& material) {
                    const float outside = material.alpha.value;
                    material.alpha = AlphaProgram{};
                    material.alpha.kind = AlphaProgram::Kind::ScreenLens;
                    material.alpha.value = outside;
                    material.alpha.lensCenter = {80.0f, 60.0f};
                    material.alpha.lensRadius = 30.0f;
                    material.alpha.lensFeather = 20.0f;
                    material.alpha.lensAlpha = 0.1f;
                    if (m % 2 == 0) material.alphaCutoff = 0.3f;
                },
                scene.materials[m]);
        const std::vector<Draw> draws = scene.draws();
        const FrameInput input = frameInput(scene, 0, draws);
        RasterCounters onDemandCounts;
        const std::vector<Seen> onDemand = record<RecordingSink<false>>(input, 0, onDemandCounts);
        std::uint64_t written = 0;
        for (const Seen& s : onDemand) written += s.count;
        ASSERT_GT(written, 1000u) << name << ": " << onDemandCounts.generated << " generated, "
                                  << onDemandCounts.discarded << " discarded, "
                                  << scene.materials.size() << " materials";
        discarded += onDemandCounts.discarded;
        for (const std::string& target : simdTargets()) {
            useSimdTarget(target);
            for (const int threads : {0, 2}) {
                RasterCounters rowCounts;
                const std::vector<Seen> rows =
                    record<LightingRecordingSink>(input, threads, rowCounts);
                EXPECT_EQ(rowCounts.generated, onDemandCounts.generated);
                EXPECT_EQ(rowCounts.depthPassed, onDemandCounts.depthPassed);
                EXPECT_EQ(rowCounts.discarded, onDemandCounts.discarded);
                EXPECT_EQ(rowCounts.stored, onDemandCounts.stored);
                int differ = 0;
                for (std::size_t i = 0; i < rows.size(); ++i)
                    differ += rows[i].count != onDemand[i].count ||
                                      !sameOrNaN(rows[i].radiance, onDemand[i].radiance)
                                  ? 1
                                  : 0;
                EXPECT_EQ(differ, 0) << name << " on " << target << ", " << threads << " threads";
            }
        }
    }
    EXPECT_GT(discarded, 0u);
}

}  // namespace
}  // namespace oitref
