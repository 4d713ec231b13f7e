// Building the glTF 2.0 document and its buffer for one frame of a scene (gltf_writer.h).
#include "gltf_writer.h"

#include "frame_description.h"
#include "material_reader.h"
#include "scene_error.h"
#include "texture_file.h"

#include "raster/projection.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>

namespace oitref {

namespace {

// glTF's component types and targets.
constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

Json floats(std::initializer_list<float> values) {
    Json a = Json::array();
    for (const float v : values) a.push_back(double(v));
    return a;
}

class Builder {
public:
    explicit Builder(Json& gltf) : gltf_(gltf) {}

    // Appends the values as a buffer view and an accessor; returns the accessor's index.
    template <class T>
    int accessor(const std::vector<T>& values, int components, int componentType, int target,
                 const char* type, bool withBounds) {
        const std::size_t offset = bin_.size();
        bin_.resize(offset + values.size() * sizeof(T));
        if (!values.empty()) std::memcpy(&bin_[offset], values.data(), values.size() * sizeof(T));
        while (bin_.size() % 4 != 0) bin_.push_back(0);  // every view starts 4-aligned
        Json& views = gltf_["bufferViews"];
        views.push_back({{"buffer", 0},
                         {"byteOffset", offset},
                         {"byteLength", values.size() * sizeof(T)},
                         {"target", target}});
        Json a = {{"bufferView", views.size() - 1},
                  {"componentType", componentType},
                  // Both component types are 4 bytes.
                  {"count", values.size() * sizeof(T) / (4 * std::size_t(components))},
                  {"type", type}};
        if (withBounds) {  // POSITION must have them
            glm::vec3 lo(0.0f), hi(0.0f);
            if constexpr (std::is_same_v<T, glm::vec3>) {
                if (!values.empty()) lo = hi = values[0];
                for (const glm::vec3& v : values) lo = glm::min(lo, v), hi = glm::max(hi, v);
            }
            a["min"] = floats({lo.x, lo.y, lo.z});
            a["max"] = floats({hi.x, hi.y, hi.z});
        }
        Json& accessors = gltf_["accessors"];
        accessors.push_back(a);
        return int(accessors.size()) - 1;
    }

    std::vector<std::uint8_t>& bin() { return bin_; }

private:
    Json& gltf_;
    std::vector<std::uint8_t> bin_;
};

// glTF's sampler for `s` (glTF 2.0 "Samplers"): Sampler::fromGltf's mapping backwards. The
// non-mipmap minification filters are the sampler of maxLod 0.25 that fromGltf makes of them;
// a bias or other LOD clamps have no glTF term (frame.json has them).
Json gltfSampler(const Sampler& s) {
    const auto wrap = [](WrapMode w) {
        return w == WrapMode::Repeat ? 10497 : w == WrapMode::MirroredRepeat ? 33648 : 33071;
    };
    const bool linear = s.minFilter == TexelFilter::Linear;
    const int min = s.minLod == 0.0f && s.maxLod == 0.25f && s.mipmapMode == MipmapMode::Nearest
                        ? (linear ? 9729 : 9728)
                        : 9984 + (linear ? 1 : 0) + (s.mipmapMode == MipmapMode::Linear ? 2 : 0);
    return {{"magFilter", s.magFilter == TexelFilter::Linear ? 9729 : 9728},
            {"minFilter", min},
            {"wrapS", wrap(s.wrapU)},
            {"wrapT", wrap(s.wrapV)}};
}

// The textures of the materials that objects draw with, each image once: texture T is
// texture-T.png, its levels L >= 1 texture-T-levelL.png. A texture must be 8-bit in the
// encoding glTF gives its role (roleEncoding): another is refused.
struct ExportedTextures {
    TextureFileNames names;
    std::vector<ExportedImage> images;

    // The image index of `slot`'s texture in `role`, the files added on its first use.
    std::size_t add(TextureRole role, const TextureSlot& slot, const std::string& material) {
        const TextureEncoding encoding = roleEncoding(role);
        if (slot.texture->format() != encodedFormat(encoding))
            throw SceneError("material '" + material + "': its " + std::string(textureKey(role)) +
                             " (" + slot.source + ") is not 8-bit " +
                             (encoding == TextureEncoding::Srgb ? "sRGB" : "linear") +
                             ", which glTF requires of it: it cannot be exported");
        const auto [it, added] = index.emplace(slot.texture.get(), index.size());
        if (added) {
            std::vector<std::string>& files = names[slot.texture.get()];
            for (int l = 0; l < slot.texture->levels(); ++l) {
                const std::string t = "texture-" + std::to_string(it->second);
                files.push_back(l == 0 ? t + ".png" : t + "-level" + std::to_string(l) + ".png");
                images.push_back({files.back(), slot.texture, l});
            }
        }
        return it->second;
    }

private:
    std::map<const Texture*, std::size_t> index;
};

// `used`: some object draws with it. A textured material no object uses draws nothing: it is
// written with its factors alone.
Json gltfMaterial(const Material& material, bool used, Json& g, ExportedTextures& textures,
                  bool& anyUnlit, bool& anyTransform) {
    const MaterialBase& b = base(material);
    Json m = {{"name", b.name}};
    forEachTexture(material, [&](TextureRole role, const TextureSlot& slot) {
        if (!used) return;
        const std::size_t image = textures.add(role, slot, b.name);
        // A glTF texture per (image, sampler) pair, a sampler per distinct one.
        const Json sampler = gltfSampler(slot.sampler);
        Json& samplers = g["samplers"];
        const auto s = std::find(samplers.begin(), samplers.end(), sampler);
        const std::size_t si = std::size_t(s - samplers.begin());
        if (s == samplers.end()) samplers.push_back(sampler);
        const Json texture = {{"source", image}, {"sampler", si}};
        Json& list = g["textures"];
        const auto t = std::find(list.begin(), list.end(), texture);
        const std::size_t ti = std::size_t(t - list.begin());
        if (t == list.end()) list.push_back(texture);
        Json info = {{"index", ti}};
        if (slot.texCoord != 0) info["texCoord"] = slot.texCoord;
        if (const UvTransform& transform = slot.transform; !transform.isIdentity()) {
            info["extensions"] = {{"KHR_texture_transform", transformJson(transform)}};
            anyTransform = true;
        }
        switch (role) {
        case TextureRole::BaseColor: m["pbrMetallicRoughness"]["baseColorTexture"] = info; break;
        case TextureRole::Emissive: m["emissiveTexture"] = info; break;
        case TextureRole::MetallicRoughness:
            m["pbrMetallicRoughness"]["metallicRoughnessTexture"] = info;
            break;
        }
    });
    glm::vec3 color(1.0f), emissive(0.0f);
    float metallic = 0.0f, roughness = 1.0f;
    std::visit(
        [&]<class M>(const M& v) {
            color = v.color;
            emissive = v.emissive;
            if constexpr (std::is_same_v<M, PbrMaterial>) {
                metallic = v.metallic;
                roughness = v.roughness;
            }
        },
        material);
    // A programmable alpha has no glTF equivalent; its constant value stands in for it here,
    // and extras.oitref has the program.
    const float alpha = b.alpha.value;
    m["pbrMetallicRoughness"]["baseColorFactor"] = floats({color.r, color.g, color.b, alpha});
    m["pbrMetallicRoughness"]["metallicFactor"] = double(metallic);
    m["pbrMetallicRoughness"]["roughnessFactor"] = double(roughness);
    const glm::vec3 e = glm::clamp(emissive, 0.0f, 1.0f);  // glTF's range
    if (e != glm::vec3(0.0f)) m["emissiveFactor"] = floats({e.r, e.g, e.b});
    const bool opaque = b.alphaMode == AlphaMode::Opaque ||
                        (b.alphaMode == AlphaMode::Blend && b.alpha.isConstant() && alpha >= 1.0f &&
                         b.alphaCutoff <= 0.0f && !(b.baseColorTexture && used));
    m["alphaMode"] = opaque ? "OPAQUE" : b.alphaMode == AlphaMode::Mask ? "MASK" : "BLEND";
    if (b.alphaMode == AlphaMode::Mask) m["alphaCutoff"] = double(b.alphaCutoff);
    if (b.cull == CullMode::None) m["doubleSided"] = true;
    if (std::holds_alternative<UnlitMaterial>(material)) {
        m["extensions"] = {{"KHR_materials_unlit", Json::object()}};
        anyUnlit = true;
    }
    return m;
}

// A node placing a light or camera at `position` looking down `direction` (its local -Z), with
// local +Y as close to world +Y as the direction allows.
glm::mat4 lookingAlong(const glm::vec3& position, const glm::vec3& direction) {
    const glm::vec3 z = -glm::normalize(direction);
    const glm::vec3 up = std::abs(z.y) > 0.999f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0, 1, 0);
    const glm::vec3 x = glm::normalize(glm::cross(up, z));
    const glm::vec3 y = glm::cross(z, x);
    return glm::mat4(glm::vec4(x, 0.0f), glm::vec4(y, 0.0f), glm::vec4(z, 0.0f),
                     glm::vec4(position, 1.0f));
}

// The glTF camera of a projection, where glTF can express it: a perspective or orthographic
// projection along -Z with 0 <= near < far (the exact matrix is in extras.oitref either way).
std::optional<Json> gltfCamera(const glm::mat4& p) {
    // glTF's matrices have nothing but the diagonal scales and the depth terms: an off-axis
    // projection (p[2][0], p[2][1]) or one that scales w has no glTF camera.
    for (const auto& [c, r] :
         {std::pair{0, 1}, {0, 2}, {0, 3}, {1, 0}, {1, 2}, {1, 3}, {2, 0}, {2, 1}, {3, 0}, {3, 1}})
        if (p[c][r] != 0.0f) return std::nullopt;
    const bool perspectiveForm = p[2][3] == -1.0f && p[3][3] == 0.0f;
    const bool orthographicForm = p[2][3] == 0.0f && p[3][3] == 1.0f;
    if (!perspectiveForm && !orthographicForm) return std::nullopt;
    const ProjectionDepth depth = projectionDepth(glm::dmat4(p));
    const bool planes = depth.nearDistance >= 0.0 && depth.farDistance > depth.nearDistance;
    if (depth.kind == ProjectionDepth::Kind::Orthographic && planes &&
        std::isfinite(depth.farDistance))
        return Json{{"type", "orthographic"},
                    {"orthographic",
                     {{"xmag", 1.0 / double(p[0][0])},
                      {"ymag", 1.0 / double(p[1][1])},
                      {"znear", depth.nearDistance},
                      {"zfar", depth.farDistance}}}};
    if (depth.kind != ProjectionDepth::Kind::Perspective || !planes || depth.nearDistance <= 0.0)
        return std::nullopt;
    Json perspective = {{"yfov", 2.0 * std::atan(1.0 / double(p[1][1]))},
                        {"aspectRatio", double(p[1][1]) / double(p[0][0])},
                        {"znear", depth.nearDistance}};
    if (std::isfinite(depth.farDistance)) perspective["zfar"] = depth.farDistance;
    return Json{{"type", "perspective"}, {"perspective", perspective}};
}

}  // namespace

GltfDocument exportGltf(const Scene& scene, int frame, const std::string& binName) {
    GltfDocument doc;
    Json& g = doc.gltf;
    g["asset"] = {{"version", "2.0"}, {"generator", "oitref export"}};
    g["scene"] = 0;
    for (const char* key : {"nodes", "meshes", "materials", "accessors", "bufferViews"})
        g[key] = Json::array();
    Builder build(g);
    bool anyUnlit = false, anyTransform = false;
    std::vector<bool> drawn(scene.materials.size(), false);
    for (const SceneObject& o : scene.objects) drawn.at(o.material) = true;
    ExportedTextures textures;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        // Made first: it adds samplers and textures to g, which may move g's members.
        Json m = gltfMaterial(scene.materials[i], drawn[i], g, textures, anyUnlit, anyTransform);
        g["materials"].push_back(std::move(m));
    }
    for (const ExportedImage& image : textures.images)
        if (image.level == 0) g["images"].push_back({{"uri", image.name}});

    // Each scene mesh's accessors once; a glTF mesh per (mesh, material) pair, since glTF puts
    // the material on the primitive.
    std::map<std::size_t, Json> attributesOf;  // scene mesh -> primitive without material
    std::map<std::pair<std::size_t, std::uint32_t>, std::size_t> gltfMeshOf;
    std::vector<std::size_t> meshOfDraw;
    Json sceneNodes = Json::array();
    for (const SceneObject& o : scene.objects) {
        const Mesh& mesh = scene.meshes.at(o.mesh);
        // glTF requires the coordinates a texture reads; oitref samples such a mesh at (0, 0).
        for (int k = 0; k < kUvSets; ++k) {
            const bool reads = std::visit([&](const auto& v) { return readsUvSet(v, k); },
                                          scene.materials.at(o.material));
            if (reads && (k == 0 ? mesh.uvs : mesh.uvs1).empty())
                throw SceneError("draw '" + o.name + "': its material's textures read set " +
                                 std::to_string(k) +
                                 ", which its mesh does not have: it cannot be exported (glTF "
                                 "requires its TEXCOORD_" +
                                 std::to_string(k) + ")");
        }
        if (!attributesOf.count(o.mesh)) {
            Json attributes = {{"POSITION", build.accessor(mesh.positions, 3, kFloat, kArrayBuffer,
                                                           "VEC3", true)}};
            // No normals: glTF's flat normals, which is what oitref does without them.
            if (!mesh.normals.empty())
                attributes["NORMAL"] =
                    build.accessor(mesh.normals, 3, kFloat, kArrayBuffer, "VEC3", false);
            // glTF numbers the sets from 0 without gaps: a mesh with a second set alone gets
            // the first as (0, 0), what oitref interpolates without one.
            if (!mesh.uvs.empty() || !mesh.uvs1.empty())
                attributes["TEXCOORD_0"] = build.accessor(
                    mesh.uvs.empty() ? std::vector<glm::vec2>(mesh.uvs1.size()) : mesh.uvs, 2,
                    kFloat, kArrayBuffer, "VEC2", false);
            if (!mesh.uvs1.empty())
                attributes["TEXCOORD_1"] =
                    build.accessor(mesh.uvs1, 2, kFloat, kArrayBuffer, "VEC2", false);
            const int indices =
                build.accessor(mesh.indices, 1, kUnsignedInt, kElementArrayBuffer, "SCALAR", false);
            attributesOf[o.mesh] = {{"attributes", attributes}, {"indices", indices}, {"mode", 4}};
        }
        const auto key = std::pair{o.mesh, o.material};
        if (!gltfMeshOf.count(key)) {
            Json primitive = attributesOf[o.mesh];
            primitive["material"] = o.material;
            g["meshes"].push_back({{"primitives", Json::array({primitive})}});
            gltfMeshOf[key] = g["meshes"].size() - 1;
        }
        meshOfDraw.push_back(gltfMeshOf[key]);
        g["nodes"].push_back({{"name", o.name},
                              {"mesh", meshOfDraw.back()},
                              {"matrix", matrixJson(o.worldFromObject)}});
        sceneNodes.push_back(g["nodes"].size() - 1);
    }

    const View view = scene.view(frame);
    if (const std::optional<Json> camera = gltfCamera(view.clipFromView)) {
        g["cameras"] = Json::array({*camera});
        const glm::mat4 worldFromView(glm::inverse(glm::dmat4(view.viewFromWorld)));
        g["nodes"].push_back(
            {{"name", "camera"}, {"camera", 0}, {"matrix", matrixJson(worldFromView)}});
        sceneNodes.push_back(g["nodes"].size() - 1);
    }

    // Lights: glTF's point and spot intensity is in candela and directional in lux, which is
    // what oitref's intensity scales (radiance I / d^2, or I).
    Json lights = Json::array();
    const auto addLight = [&](Json light, const glm::mat4& place) {
        lights.push_back(std::move(light));
        g["nodes"].push_back(
            {{"name", "light " + std::to_string(lights.size() - 1)},
             {"extensions", {{"KHR_lights_punctual", {{"light", lights.size() - 1}}}}},
             {"matrix", matrixJson(place)}});
        sceneNodes.push_back(g["nodes"].size() - 1);
    };
    for (const PointLight& l : scene.lights.points) {
        Json light = {{"type", "point"},
                      {"color", floats({l.color.r, l.color.g, l.color.b})},
                      {"intensity", double(l.intensity)}};
        if (l.range > 0.0f) light["range"] = double(l.range);
        addLight(light, glm::translate(glm::mat4(1.0f), l.position));
    }
    for (const SpotLight& l : scene.lights.spots) {
        Json light = {{"type", "spot"},
                      {"color", floats({l.color.r, l.color.g, l.color.b})},
                      {"intensity", double(l.intensity)},
                      {"spot",
                       {{"innerConeAngle", std::acos(double(l.cosInner))},
                        {"outerConeAngle", std::acos(double(l.cosOuter))}}}};
        if (l.range > 0.0f) light["range"] = double(l.range);
        addLight(light, lookingAlong(l.position, l.direction));
    }
    for (const DirectionalLight& l : scene.lights.directionals)
        addLight({{"type", "directional"},
                  {"color", floats({l.color.r, l.color.g, l.color.b})},
                  {"intensity", double(l.intensity)}},
                 lookingAlong(glm::vec3(0.0f), l.direction));
    Json used = Json::array();
    if (!lights.empty()) {
        g["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
        used.push_back("KHR_lights_punctual");
    }
    if (anyUnlit) used.push_back("KHR_materials_unlit");
    if (anyTransform) used.push_back("KHR_texture_transform");
    if (!used.empty()) g["extensionsUsed"] = used;
    g["scenes"] = Json::array({{{"nodes", sceneNodes}}});

    doc.bin = std::move(build.bin());
    g["buffers"] = Json::array({{{"uri", binName}, {"byteLength", doc.bin.size()}}});
    doc.frame = describeFrame(scene, frame, meshOfDraw, textures.names);
    doc.images = std::move(textures.images);
    g["extras"] = {{"oitref", doc.frame}};
    return doc;
}

}  // namespace oitref
