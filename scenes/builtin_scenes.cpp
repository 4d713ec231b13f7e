// The built-in scenes planes, soup and many-lights: their parameter defaults, build functions and
// the table that lists them (builtin_scenes.h).
#include "builtin_scenes.h"

#include "generator_reader.h"
#include "generators.h"
#include "scene_assembly.h"

#include "raster/limits.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <limits>
#include <random>
#include <string>

namespace oitref {

namespace {

void readResolution(JsonReader& p, Camera& camera) {
    camera.width = p.integer("width", camera.width, 1, limits::kMaxViewport);
    camera.height = p.integer("height", camera.height, 1, limits::kMaxViewport);
}

UnlitMaterial twoSidedUnlit(std::string name) {
    UnlitMaterial m;
    m.name = std::move(name);
    m.cull = CullMode::None;
    return m;
}

Json planesDefaults() {
    return {{"n", 16}, {"alpha", 0.5}, {"order", "b2f"}, {"width", 1024}, {"height", 1024}};
}

// `planes` exactly as docs/scene-format.md "Built-in scenes" defines it: identity view and
// projection given as explicit matrices, so that the quads' positions are their NDC positions and
// every pixel has a closed-form answer.
Scene buildPlanes(JsonReader& p) {
    Scene scene;
    scene.name = "planes";
    scene.summary = std::string(builtinScenes()[0].summary);
    // The same reader, and bounds, as the `planes` generator of a scene file.
    std::vector<GeneratedPart> parts = readPlanes(p);
    readResolution(p, scene.camera);
    p.finish();
    scene.camera.explicitMatrices = true;
    scene.camera.viewFromWorld = glm::mat4(1.0f);
    scene.camera.clipFromView = glm::mat4(1.0f);
    const std::uint32_t material = addMaterial(scene, twoSidedUnlit("plane"));
    addGeneratedParts(scene, std::move(parts), "plane", material, glm::mat4(1.0f), "planes");
    return scene;
}

Json soupDefaults() {
    return {{"seed", 1},        {"count", 1000}, {"alpha_min", 0.2},
            {"alpha_max", 0.8}, {"width", 1024}, {"height", 1024}};
}

Scene buildSoup(JsonReader& p) {
    Scene scene;
    scene.name = "soup";
    scene.summary = std::string(builtinScenes()[1].summary);
    const auto seed = std::uint64_t(p.at("seed").integer(0, std::numeric_limits<int>::max()));
    const int count = p.at("count").integer(1, 1'000'000);
    const float alphaMin = p.at("alpha_min").unitInterval();
    const float alphaMax = p.at("alpha_max").unitInterval();
    if (alphaMin > alphaMax) p.fail("alpha_min is greater than alpha_max");
    readResolution(p, scene.camera);
    p.finish();
    scene.camera.pose = {{0.0f, 0.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    const std::uint32_t material = addMaterial(scene, twoSidedUnlit("soup"));
    addGeneratedParts(scene, soupParts(seed, count, 1.0f, 0.3f, alphaMin, alphaMax), "triangle",
                      material, glm::mat4(1.0f), "soup");
    return scene;
}

Json manyLightsDefaults() {
    return {{"lights", 256}, {"radius", 1.0}, {"seed", 1},
            {"alpha", 0.3},  {"width", 1024}, {"height", 768}};
}

PbrMaterial pbr(std::string name, glm::vec3 color, float roughness, float metallic = 0.0f) {
    PbrMaterial m;
    m.name = std::move(name);
    m.color = color;
    m.roughness = roughness;
    m.metallic = metallic;
    return m;
}

// Seed 000 §4.3's case for the light grid: hundreds of small point lights over a floor, seen
// through rows of glass panes (Fresnel alpha) and around tinted spheres, so that most
// fragments, transparent ones included, are reached by few of the lights.
Scene buildManyLights(JsonReader& p) {
    Scene scene;
    scene.name = "many-lights";
    scene.summary = std::string(builtinScenes()[2].summary);
    const int count = p.at("lights").integer(0, 100'000);
    const float radius = p.at("radius").number();
    if (!(radius > 0.0f)) p.at("radius").fail("expected a radius > 0");
    const auto seed = std::uint64_t(p.at("seed").integer(0, std::numeric_limits<int>::max()));
    const float alpha = p.at("alpha").unitInterval();
    readResolution(p, scene.camera);
    p.finish();
    scene.camera.pose = {{0.0f, 4.5f, 9.5f}, {0.0f, 0.3f, 0.0f}, {0.0f, 1.0f, 0.0f}};
    scene.camera.fovYDegrees = 50.0f;
    scene.camera.nearPlane = 0.1f;
    scene.camera.farPlane = 50.0f;

    const std::uint32_t floor =
        addMaterial(scene, pbr("floor", glm::vec3(0.55f, 0.55f, 0.5f), 0.7f));
    PbrMaterial glass = pbr("glass", glm::vec3(0.75f, 0.85f, 0.95f), 0.15f);
    glass.alpha = {AlphaProgram::Kind::Fresnel, alpha};
    glass.cull = CullMode::None;
    const std::uint32_t panes = addMaterial(scene, glass);
    PbrMaterial tinted = pbr("tinted", glm::vec3(0.9f, 0.5f, 0.3f), 0.4f, 0.5f);
    tinted.alpha.value = 0.5f;
    tinted.cull = CullMode::None;
    const std::uint32_t spheres = addMaterial(scene, tinted);

    const glm::mat4 flat = glm::rotate(glm::mat4(1.0f), -glm::half_pi<float>(), {1, 0, 0});
    addObject(scene, "floor", addMesh(scene, quadMesh({14.0f, 14.0f}), "many-lights floor"), floor,
              flat);
    const std::size_t pane = addMesh(scene, quadMesh({11.0f, 2.4f}), "many-lights pane");
    for (int i = 0; i < 4; ++i)
        addObject(scene, "pane", pane, panes,
                  glm::translate(glm::mat4(1.0f), {0.0f, 1.2f, -4.5f + 3.0f * float(i)}),
                  indexSuffix(i));
    const std::size_t ball = addMesh(scene, sphereMesh(0.55f, 16, 32), "many-lights sphere");
    for (int i = 0; i < 6; ++i)
        addObject(scene, "sphere", ball, spheres,
                  glm::translate(glm::mat4(1.0f),
                                 {-5.0f + 2.0f * float(i), 0.55f, -3.0f + 1.2f * float(i % 3)}),
                  indexSuffix(i));

    std::mt19937_64 rng(seed);
    const auto uniform = [&rng](float lo, float hi) {
        return lo + (hi - lo) * float(double(rng() >> 11) * 0x1.0p-53);
    };
    scene.lights.ambient = glm::vec3(0.02f);
    scene.background = glm::vec4(0.02f, 0.02f, 0.03f, 1.0f);
    for (int i = 0; i < count; ++i) {
        PointLight l;
        l.position = {uniform(-6.5f, 6.5f), uniform(0.15f, 2.8f), uniform(-6.5f, 6.5f)};
        l.color = {uniform(0.3f, 1.0f), uniform(0.3f, 1.0f), uniform(0.3f, 1.0f)};
        l.intensity = 1.5f * radius * radius;
        l.range = radius;
        scene.lights.points.push_back(l);
    }
    return scene;
}

constexpr BuiltinScene kBuiltinScenes[] = {
    {"planes",
     "N full-viewport quads at fixed NDC depths, closed-form answer (n, alpha, order=b2f|f2b)",
     planesDefaults, buildPlanes},
    {"soup", "random transparent triangles in a cube (seed, count, alpha_min, alpha_max)",
     soupDefaults, buildSoup},
    {"many-lights",
     "hundreds of small point lights over a floor, glass panes and spheres (000 §4.3; lights, "
     "radius, seed, alpha)",
     manyLightsDefaults, buildManyLights},
};

}  // namespace

std::span<const BuiltinScene> builtinScenes() {
    return kBuiltinScenes;
}

const BuiltinScene* findBuiltinScene(std::string_view name) {
    for (const BuiltinScene& s : kBuiltinScenes)
        if (s.name == name) return &s;
    return nullptr;
}

}  // namespace oitref
