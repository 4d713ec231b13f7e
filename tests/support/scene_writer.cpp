// The scene-file writer of the property tests (scene_writer.h).
#include "scene_writer.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace oitref::test {

namespace {

using Json = nlohmann::json;

Json matrix(const glm::mat4& m) {
    Json out = Json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out.push_back(double(m[c][r]));
    return out;
}

Json vec3(const glm::vec3& v) {
    return Json::array({double(v.x), double(v.y), double(v.z)});
}

Json material(const Material& m) {
    return std::visit(
        [](const auto& v) -> Json {
            using M = std::decay_t<decltype(v)>;
            if (!v.alpha.isConstant() || v.alphaCutoff != 0.0f)
                throw std::invalid_argument("scene writer: only constant alpha");
            Json j;
            if constexpr (std::is_same_v<M, UnlitMaterial>)
                j["model"] = "unlit";
            else if constexpr (std::is_same_v<M, LambertMaterial>)
                j["model"] = "lambert";
            else
                throw std::invalid_argument("scene writer: only unlit and lambert materials");
            j["color"] = vec3(v.color);
            j["alpha"] = double(v.alpha.value);
            j["cull"] = v.cull == CullMode::Back    ? "back"
                        : v.cull == CullMode::Front ? "front"
                                                    : "none";
            return j;
        },
        m);
}

}  // namespace

std::string sceneFileText(const Scene& scene, const std::string& summary) {
    if (!scene.camera.explicitMatrices || !scene.cameraPath.empty())
        throw std::invalid_argument("scene writer: explicit camera matrices only");
    Json j;
    j["summary"] = summary;
    j["camera"] = {{"view_from_world", matrix(scene.camera.viewFromWorld)},
                   {"clip_from_view", matrix(scene.camera.clipFromView)},
                   {"width", scene.camera.width},
                   {"height", scene.camera.height}};
    const glm::vec4 b = scene.background;
    if (b.a != 0.0f && b.a != 1.0f)
        throw std::invalid_argument("scene writer: background alpha 0 or 1 only");
    j["background"] = {double(b.r), double(b.g), double(b.b), double(b.a)};
    Json objects = Json::array();
    for (const SceneObject& o : scene.objects) {
        const Mesh& mesh = scene.meshes[o.mesh];
        Json positions = Json::array(), indices = Json::array();
        for (const glm::vec3& p : mesh.positions)
            for (int k = 0; k < 3; ++k) positions.push_back(double(p[k]));
        for (const std::uint32_t i : mesh.indices) indices.push_back(i);
        Json object = {{"name", o.name},
                       {"material", material(scene.materials[o.material])},
                       {"matrix", matrix(o.worldFromObject)},
                       {"mesh", {{"positions", positions}, {"indices", indices}}}};
        if (!mesh.normals.empty() || !mesh.uvs.empty())
            throw std::invalid_argument("scene writer: meshes without normals and uvs only");
        objects.push_back(object);
    }
    j["objects"] = objects;
    const LightSet& l = scene.lights;
    if (!l.points.empty() || l.ambient != glm::vec3(0.0f)) {
        Json points = Json::array();
        for (const PointLight& p : l.points)
            points.push_back({{"position", vec3(p.position)},
                              {"color", vec3(p.color)},
                              {"intensity", double(p.intensity)},
                              {"range", double(p.range)}});
        j["lights"] = {{"ambient", vec3(l.ambient)}, {"point", points}};
    }
    if (!l.spots.empty() || !l.directionals.empty())
        throw std::invalid_argument("scene writer: ambient and point lights only");
    return j.dump(1);
}

void writeSceneFile(const Scene& scene, const std::string& summary,
                    const std::filesystem::path& file) {
    std::ofstream(file, std::ios::binary) << sceneFileText(scene, summary) << "\n";
}

}  // namespace oitref::test
