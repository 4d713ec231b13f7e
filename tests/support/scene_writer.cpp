// The scene-file writer of the property tests (scene_writer.h).
#include "scene_writer.h"

#include "scenes/material_reader.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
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

// The texture files a scene names, by texture: written beside the scene file as they come.
class TextureFiles {
public:
    explicit TextureFiles(const std::filesystem::path& scene) : scene_(scene) {}

    std::string nameOf(const Texture& t) {
        const auto it = names_.find(&t);
        if (it != names_.end()) return it->second;
        if (t.format() == TexelFormat::Float32)
            throw std::invalid_argument("scene writer: 8-bit textures only");
        const std::string name =
            scene_.stem().string() + ".texture" + std::to_string(names_.size()) + ".png";
        OIIO::ImageSpec spec(t.width(0), t.height(0), 4, OIIO::TypeDesc::UINT8);
        spec.attribute("oiio:UnassociatedAlpha", 1);  // the codes as they are, not divided by alpha
        const std::unique_ptr<OIIO::ImageOutput> out =
            OIIO::ImageOutput::create((scene_.parent_path() / name).string());
        if (!out || !out->open((scene_.parent_path() / name).string(), spec) ||
            !out->write_image(OIIO::TypeDesc::UINT8, t.codes(0).data()) || !out->close())
            throw std::invalid_argument("scene writer: cannot write " + name);
        return names_[&t] = name;
    }

private:
    std::filesystem::path scene_;
    std::map<const Texture*, std::string> names_;
};

Json texture(const TextureSlot& slot, TextureFiles& files) {
    const Texture& t = *slot.texture;
    if (t.levels() != 1 && t.levels() != fullMipLevels(t.width(0), t.height(0)))
        throw std::invalid_argument("scene writer: one level or the full chain only");
    return {{"file", files.nameOf(t)},
            {"encoding", t.format() == TexelFormat::Srgb8 ? "srgb" : "linear"},
            {"mipmaps", t.levels() > 1},
            {"tex_coord", slot.texCoord},
            {"sampler", samplerJson(slot.sampler)},
            {"transform", transformJson(slot.transform)}};
}

Json material(const Material& m, TextureFiles& files) {
    return std::visit(
        [&](const auto& v) -> Json {
            using M = std::decay_t<decltype(v)>;
            if (!v.alpha.isConstant())
                throw std::invalid_argument("scene writer: only constant alpha");
            Json j;
            if constexpr (std::is_same_v<M, UnlitMaterial>) {
                j["model"] = "unlit";
            } else if constexpr (std::is_same_v<M, LambertMaterial>) {
                j["model"] = "lambert";
            } else if constexpr (std::is_same_v<M, PbrMaterial>) {
                j["model"] = "pbr";
                j["roughness"] = double(v.roughness);
                j["metallic"] = double(v.metallic);
            } else {
                throw std::invalid_argument("scene writer: only unlit, lambert and pbr materials");
            }
            j["color"] = vec3(v.color);
            j["emissive"] = vec3(v.emissive);
            j["alpha"] = double(v.alpha.value);
            j["alpha_cutoff"] = double(v.alphaCutoff);
            j["alpha_mode"] = std::string(alphaModeName(v.alphaMode));
            forEachTexture(v, [&](TextureRole role, const TextureSlot& slot) {
                j[std::string(textureKey(role))] = texture(slot, files);
            });
            j["cull"] = v.cull == CullMode::Back    ? "back"
                        : v.cull == CullMode::Front ? "front"
                                                    : "none";
            return j;
        },
        m);
}

}  // namespace

void writeSceneFile(const Scene& scene, const std::string& summary,
                    const std::filesystem::path& file) {
    TextureFiles files(file);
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
                       {"material", material(scene.materials[o.material], files)},
                       {"matrix", matrix(o.worldFromObject)},
                       {"mesh", {{"positions", positions}, {"indices", indices}}}};
        for (const auto& [key, set] : {std::pair{"uvs", &mesh.uvs}, {"uvs1", &mesh.uvs1}}) {
            if (set->empty()) continue;
            Json uvs = Json::array();
            for (const glm::vec2& uv : *set)
                uvs.push_back(double(uv.x)), uvs.push_back(double(uv.y));
            object["mesh"][key] = uvs;
        }
        if (!mesh.normals.empty())
            throw std::invalid_argument("scene writer: meshes without normals only");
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
    std::ofstream(file, std::ios::binary) << j.dump(1) << "\n";
}

}  // namespace oitref::test
