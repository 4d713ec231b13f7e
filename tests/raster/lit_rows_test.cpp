// The rasterizer's lit rows give the bits of lighting one fragment at a time: lightRow
// (raster/lit_rows.h) against evaluateLighting per fragment at every Highway target, under a
// LightSet and under a light-grid cell, on random rows and lights built to break it (fragments
// on a light, normals away from every light, zero and NaN inputs, ranges that end at the
// fragment); evaluateLighting against the glm formulas it replaced; and whole frames of lit
// scenes, where a sink that lets the rasterizer light its fragments in rows (shades()) must see
// the radiance and inputs that one lighting each fragment on demand sees, with AttributeRow's
// inputs against interpolateAttributes.
#include "raster/executor.h"
#include "raster/lit_rows.h"
#include "raster/pipeline.h"
#include "raster/simd_target.h"
#include "scenes/scene_loader.h"
#include "shading/light_grid.h"

#include <glm/gtc/constants.hpp>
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
        // Every other trial, a light-grid cell that keeps some of the local lights.
        const std::uint32_t local[32] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10,
                                         11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21,
                                         22, 23, 24, 25, 26, 27, 28, 29, 30, 31};
        const std::uint32_t words = std::uint32_t(rng()) & ((1u << lights.localCount()) - 1u);
        const LightCell cell{&lights, &words, local, 1};
        const bool inCell = trial % 2 == 1;
        RadianceRow out;
        if (inCell)
            lightRow(material, row, cell, eye, out);
        else
            lightRow(material, row, lights, eye, out);
        for (int j = 0; j < n; ++j) {
            const glm::vec3 expected =
                inCell ? evaluateLighting(material, surfaces[j], positions[j], cell, eye)
                       : evaluateLighting(material, surfaces[j], positions[j], lights, eye);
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

// The glm formulas of the light evaluation as they were before shading/lighting-inl.h took them
// over, kept here as the oracle that the move changed no bit.
namespace glm_formulas {

struct Sample {
    glm::vec3 toLight, radiance;
};
Sample sample(const PointLight& light, const glm::vec3& p) {
    const glm::vec3 d = light.position - p;
    const float dist2 = glm::max(glm::dot(d, d), 1e-8f);
    float window = 1.0f;
    if (light.range > 0.0f) {
        const float r = dist2 / (light.range * light.range);
        const float w = glm::clamp(1.0f - r * r, 0.0f, 1.0f);
        window = w * w;
    }
    return {d * (1.0f / glm::sqrt(dist2)), light.color * (light.intensity * window / dist2)};
}
Sample sample(const SpotLight& light, const glm::vec3& p) {
    Sample s = sample(PointLight{light.position, light.color, light.intensity, light.range}, p);
    const float t = glm::clamp((glm::dot(-s.toLight, light.direction) - light.cosOuter) /
                                   (light.cosInner - light.cosOuter),
                               0.0f, 1.0f);
    s.radiance *= t * t;
    return s;
}
Sample sample(const DirectionalLight& light, const glm::vec3&) {
    return {-glm::normalize(light.direction), light.color * light.intensity};
}
template <class Brdf>
glm::vec3 accumulate(const LightSet& lights, const glm::vec3& p, const glm::vec3& n, Brdf&& brdf) {
    glm::vec3 sum(0.0f);
    lights.forEachLight([&](const auto& light) {
        const Sample s = sample(light, p);
        const float cosTheta = glm::dot(n, s.toLight);
        if (cosTheta > 0.0f) sum += brdf(s.toLight, cosTheta) * s.radiance * cosTheta;
    });
    return sum;
}
glm::vec3 light(const LambertMaterial&, const Surface& s, const glm::vec3& p,
                const LightSet& lights, const glm::vec3&) {
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const glm::vec3 lit =
        accumulate(lights, p, s.normal, [&](const glm::vec3&, float) { return diffuse; });
    return s.emissive + s.baseColor * lights.ambient + lit;
}
glm::vec3 light(const BlinnPhongMaterial& m, const Surface& s, const glm::vec3& p,
                const LightSet& lights, const glm::vec3& eye) {
    const glm::vec3 v = glm::normalize(eye - p);
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const float norm = (m.shininess + 8.0f) * (kInvPi / 8.0f);
    const glm::vec3 lit = accumulate(lights, p, s.normal, [&](const glm::vec3& l, float) {
        const glm::vec3 h = glm::normalize(l + v);
        const float nh = glm::max(glm::dot(s.normal, h), 0.0f);
        return diffuse + m.specular * (norm * glm::pow(nh, m.shininess));
    });
    return s.emissive + s.baseColor * lights.ambient + lit;
}
glm::vec3 light(const PbrMaterial&, const Surface& s, const glm::vec3& p, const LightSet& lights,
                const glm::vec3& eye) {
    const glm::vec3 v = glm::normalize(eye - p);
    const glm::vec3& n = s.normal;
    const float nv = glm::max(glm::dot(n, v), 1e-4f);
    const float alpha = glm::max(s.roughness * s.roughness, 1e-3f);
    const float a2 = alpha * alpha;
    const float k = (s.roughness + 1.0f) * (s.roughness + 1.0f) / 8.0f;
    const float gv = nv / (nv * (1.0f - k) + k);
    const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), s.baseColor, s.metallic);
    const glm::vec3 diffuse = s.baseColor * ((1.0f - s.metallic) * kInvPi);
    const glm::vec3 lit = accumulate(lights, p, n, [&](const glm::vec3& l, float nl) {
        const glm::vec3 h = glm::normalize(l + v);
        const float nh = glm::max(glm::dot(n, h), 0.0f);
        const float vh = glm::max(glm::dot(v, h), 0.0f);
        const float q = nh * nh * (a2 - 1.0f) + 1.0f;
        const float d = a2 / (glm::pi<float>() * q * q);
        const float g = gv * (nl / (nl * (1.0f - k) + k));
        const float c = 1.0f - vh, c2 = c * c;
        const glm::vec3 f = f0 + (1.0f - f0) * (c2 * c2 * c);
        return diffuse + f * (d * g / (4.0f * nl * nv));
    });
    return s.emissive + s.baseColor * lights.ambient + lit;
}

}  // namespace glm_formulas

template <class M> void compareWithGlm(std::mt19937& rng) {
    for (int trial = 0; trial < 20000; ++trial) {
        const M material = litMaterial<M>(rng);
        const Surface s = randomSurface(rng);
        const glm::vec3 p = pick3(rng, -2.0f, 2.0f, {0.0f});
        const LightSet lights = randomLights(rng, p);
        const glm::vec3 eye = rng() % 6 == 0 ? p : pick3(rng, -4.0f, 4.0f, {});
        const glm::vec3 got = evaluateLighting(material, s, p, lights, eye);
        const glm::vec3 expected = glm_formulas::light(material, s, p, lights, eye);
        ASSERT_TRUE(sameOrNaN(got, expected)) << "trial " << trial;
    }
}

TEST(LitRows, TheScalarFormulasKeepTheGlmBits) {
    std::mt19937 rng(7);
    compareWithGlm<LambertMaterial>(rng);
    compareWithGlm<BlinnPhongMaterial>(rng);
    compareWithGlm<PbrMaterial>(rng);
}

// What a sink saw of the fragments written at each pixel: how many, a hash of the bits of their
// radiance in the order they came, and the last one's inputs.
struct Seen {
    std::uint64_t count = 0;
    std::uint64_t radiance = 0;  // FNV-1a over each fragment's radiance, in order
    FragmentInput input;
    float l1 = 0, l2 = 0;
    std::uint32_t triangle = 0;
};

// Takes every fragment that passes a depth test of its own (which drops a few pixels' fragments,
// depending on the depth) and reads its radiance; with kRows it lets the rasterizer light those
// of surfaces whose alpha is under 0.7 (shades()), so that a row mixes both kinds.
template <bool kRows> struct RecordingSink {
    RecordingSink(std::vector<Seen>& s, int w) : seen(s), width(w) {}
    std::vector<Seen>& seen;
    int width;

    bool accepts(Opacity) const { return true; }
    bool test(int local, const DepthKey& key) const { return local % 7 != 3 || key.depth < 0.5f; }
    template <class F> bool write(int, const DepthKey&, const F& f) {
        Seen& s = seen[std::size_t(f.input.pixel.y) * std::size_t(width) + f.input.pixel.x];
        ++s.count;
        const glm::vec3 c = f.radiance();
        for (const float v : {c.x, c.y, c.z})
            s.radiance = (s.radiance ^ std::bit_cast<std::uint32_t>(v)) * 1099511628211ull;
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

// The lit scenes in Lambert (a small hairball, three-objects), Blinn-Phong (the engine's glass)
// and physically based materials (the atrium, many-lights), and unlit planes, through a screen
// lens that changes the alpha within triangles and discards some fragments, at 0 and 2 threads
// and every target.
TEST(LitRows, RasterizerLightsAsEachFragmentWouldItself) {
    const TargetGuard guard;
    const char* const scenes[] = {"hairball:count=300",    "three-objects",
                                  "engine:material=glass", "atrium",
                                  "many-lights",           "planes:n=8"};
    std::uint64_t discarded = 0;
    for (const char* name : scenes) {
        Scene scene = loadScene(name);
        scene.camera.width = 160;
        scene.camera.height = 120;
        // Every material turns to alpha 0.1 inside a screen lens with a soft edge, so that the
        // fragments of one triangle, even of one row, differ in whether shades() takes them;
        // every other one, from the second, discards those under 0.3 (in the lens and on part of
        // its edge).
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
                    if (m % 2 == 1) material.alphaCutoff = 0.3f;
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
                                      rows[i].radiance != onDemand[i].radiance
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
