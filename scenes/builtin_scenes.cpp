#include "builtin_scenes.h"

#include "generators.h"
#include "scene_assembly.h"

#include "raster/limits.h"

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

// DESIGN.md `planes`, exactly: identity view and projection given as explicit matrices, so
// that the quads' positions are their NDC positions and every pixel has a closed-form answer.
Scene buildPlanes(JsonReader& p) {
    Scene scene;
    scene.name = "planes";
    scene.summary = std::string(builtinScenes()[0].summary);
    const int n = p.at("n").integer(1, 4096);
    const float alpha = p.at("alpha").unitInterval();
    JsonReader order = p.at("order");
    if (order.string() != "b2f" && order.string() != "f2b")
        order.fail("expected \"b2f\" or \"f2b\", got \"" + order.string() + "\"");
    readResolution(p, scene.camera);
    p.finish();
    scene.camera.explicitMatrices = true;
    scene.camera.viewFromWorld = glm::mat4(1.0f);
    scene.camera.clipFromView = glm::mat4(1.0f);
    const std::uint32_t material = addMaterial(scene, twoSidedUnlit("plane"));
    addGeneratedParts(scene, planesParts(n, alpha, order.string() == "b2f"), "plane", material,
                      glm::mat4(1.0f), "planes");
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

constexpr BuiltinScene kBuiltinScenes[] = {
    {"planes",
     "N full-viewport quads at fixed NDC depths, closed-form answer (n, alpha, order=b2f|f2b)",
     planesDefaults, buildPlanes},
    {"soup", "random transparent triangles in a cube (seed, count, alpha_min, alpha_max)",
     soupDefaults, buildSoup},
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
