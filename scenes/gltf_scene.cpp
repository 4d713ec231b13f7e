// Loading a glTF 2.0 scene (gltf_scene.h): Assimp gives the meshes, their nodes' transforms and
// the materials; the camera and lights come from the JSON, because Assimp 5.2's glTF importer
// stores yfov times aspectRatio as the horizontal field of view and folds light intensities into
// colours; extras.oitref, when present, restores an exported frame exactly.
#include "gltf_scene.h"

#include "assimp_file.h"
#include "assimp_glm.h"
#include "frame_description.h"
#include "gltf_assimp_match.h"
#include "gltf_data.h"
#include "gltf_file.h"
#include "gltf_textures.h"
#include "input_file.h"
#include "mesh_check.h"

#include "raster/limits.h"

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace oitref {

namespace fs = std::filesystem;

namespace {

// The extensions oitref reads: a file may require them, and uses any other only with a line
// saying it is left out (KHR_materials_clearcoat, KHR_materials_emissive_strength, ...).
const std::set<std::string> kSupportedRequired = {"KHR_materials_unlit", "KHR_lights_punctual",
                                                  "KHR_texture_transform"};

std::vector<double> numbersOf(const Json& j, std::size_t count, const std::string& what,
                              const std::string& name) {
    if (!j.is_array() || j.size() != count)
        throw SceneError(name + ": " + what + ": expected " + std::to_string(count) + " numbers");
    std::vector<double> v;
    for (const Json& x : j) {
        if (!x.is_number() || !std::isfinite(x.get<double>()))
            throw SceneError(name + ": " + what + ": expected finite numbers");
        v.push_back(x.get<double>());
    }
    return v;
}

// A node's local transform: its matrix, or translation * rotation * scale.
glm::dmat4 localTransform(const Json& node, const std::string& what, const std::string& name) {
    if (node.contains("matrix")) {
        const std::vector<double> m = numbersOf(node["matrix"], 16, what + ".matrix", name);
        glm::dmat4 out;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) out[c][r] = m[std::size_t(c * 4 + r)];
        return out;
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (node.contains("translation")) {
        const auto v = numbersOf(node["translation"], 3, what + ".translation", name);
        t = glm::translate(glm::dmat4(1.0), {v[0], v[1], v[2]});
    }
    if (node.contains("rotation")) {
        const auto q = numbersOf(node["rotation"], 4, what + ".rotation", name);
        r = glm::mat4_cast(glm::normalize(glm::dquat(q[3], q[0], q[1], q[2])));
    }
    if (node.contains("scale")) {
        const auto v = numbersOf(node["scale"], 3, what + ".scale", name);
        s = glm::scale(glm::dmat4(1.0), {v[0], v[1], v[2]});
    }
    return t * r * s;
}

// Every node of the default scene with its world transform, in depth-first order.
std::vector<std::pair<std::size_t, glm::dmat4>> placedNodes(const Json& g,
                                                            const std::string& name) {
    std::vector<std::pair<std::size_t, glm::dmat4>> placed;
    const Json nodes = g.value("nodes", Json::array());
    const std::size_t sceneIndex = g.value("scene", 0u);
    if (!g.contains("scenes") || !g["scenes"].is_array() || sceneIndex >= g["scenes"].size())
        return placed;
    std::vector<bool> visited(nodes.size(), false);
    const auto visit = [&](auto& self, std::size_t i, const glm::dmat4& parent) -> void {
        if (i >= nodes.size() || visited[i])
            throw SceneError(name + ": nodes[" + std::to_string(i) +
                             "]: missing, or reached twice (a cycle?)");
        visited[i] = true;
        const glm::dmat4 world =
            parent * localTransform(nodes[i], "nodes[" + std::to_string(i) + "]", name);
        placed.emplace_back(i, world);
        for (const Json& c : nodes[i].value("children", Json::array()))
            self(self, c.get<std::size_t>(), world);
    };
    for (const Json& n : g["scenes"][sceneIndex].value("nodes", Json::array()))
        visit(visit, n.get<std::size_t>(), glm::dmat4(1.0));
    return placed;
}

// glTF's projection matrices (glTF 2.0 specification, "Projection Matrices").
glm::mat4 gltfProjection(const Json& camera, const std::string& what, const std::string& name,
                         float& aspect) {
    const std::string type = camera.value("type", "");
    const auto number = [&](const Json& j, const char* key, std::optional<double> fallback = {}) {
        if (!j.contains(key)) {
            if (fallback) return *fallback;
            throw SceneError(name + ": " + what + ": no " + key);
        }
        const double v = j[key].is_number() ? j[key].get<double>() : NAN;
        if (!(std::isfinite(v) && v > 0))
            throw SceneError(name + ": " + what + "." + key + ": expected a number > 0");
        return v;
    };
    glm::dmat4 p(0.0);
    if (type == "perspective" && camera.contains("perspective")) {
        const Json& c = camera["perspective"];
        const double yfov = number(c, "yfov"), n = number(c, "znear");
        const double a = number(c, "aspectRatio", 1.0);
        if (!(yfov < M_PI)) throw SceneError(name + ": " + what + ".yfov: expected less than pi");
        const double t = std::tan(0.5 * yfov);
        p[0][0] = 1.0 / (a * t);
        p[1][1] = 1.0 / t;
        p[2][3] = -1.0;
        if (c.contains("zfar")) {
            const double f = number(c, "zfar");
            if (!(f > n)) throw SceneError(name + ": " + what + ": zfar must exceed znear");
            p[2][2] = (f + n) / (n - f);
            p[3][2] = 2.0 * f * n / (n - f);
        } else {  // infinite far plane
            p[2][2] = -1.0;
            p[3][2] = -2.0 * n;
        }
        aspect = float(a);
    } else if (type == "orthographic" && camera.contains("orthographic")) {
        const Json& c = camera["orthographic"];
        const double x = number(c, "xmag"), y = number(c, "ymag"), f = number(c, "zfar");
        const double n = c.value("znear", 0.0);
        if (!(n >= 0.0 && std::isfinite(n)))
            throw SceneError(name + ": " + what + ".znear: expected a number >= 0");
        if (!(f > n)) throw SceneError(name + ": " + what + ": zfar must exceed znear");
        p[0][0] = 1.0 / x;
        p[1][1] = 1.0 / y;
        p[2][2] = 2.0 / (n - f);
        p[3][2] = (f + n) / (n - f);
        p[3][3] = 1.0;
        aspect = float(x / y);
    } else {
        throw SceneError(name + ": " + what + ": expected a perspective or orthographic camera");
    }
    return glm::mat4(p);
}

// The camera `index` of the file, placed by the first node that uses it.
bool readCamera(const Json& g, const std::vector<std::pair<std::size_t, glm::dmat4>>& placed,
                std::size_t index, Camera& camera, const std::string& name) {
    const Json cameras = g.value("cameras", Json::array());
    if (index >= cameras.size()) return false;
    const std::string what = "cameras[" + std::to_string(index) + "]";
    for (const auto& [node, world] : placed) {
        const Json& n = g["nodes"][node];
        if (!n.contains("camera") || n["camera"] != index) continue;
        float aspect = 1.0f;
        camera.clipFromView = gltfProjection(cameras[index], what, name, aspect);
        const double det = glm::determinant(world);
        if (!(std::abs(det) > 0.0) || !std::isfinite(det))
            throw SceneError(name + ": nodes[" + std::to_string(node) +
                             "]: the camera's node transform is singular (a zero scale?)");
        camera.viewFromWorld = glm::mat4(glm::inverse(world));
        camera.explicitMatrices = true;
        camera.width = 1024;
        camera.height = std::clamp(int(std::lround(1024.0f / aspect)), 1, limits::kMaxViewport);
        return true;
    }
    throw SceneError(name + ": " + what + " is not placed by any node of the scene");
}

// KHR_lights_punctual: point and spot intensity in candela, directional in lux, which is what
// oitref's intensity scales (radiance I / d^2, or I).
void readLights(const Json& g, const std::vector<std::pair<std::size_t, glm::dmat4>>& placed,
                LightSet& lights, const std::string& name) {
    const Json defs = g.contains("extensions") && g["extensions"].contains("KHR_lights_punctual")
                          ? g["extensions"]["KHR_lights_punctual"].value("lights", Json::array())
                          : Json::array();
    for (const auto& [node, world] : placed) {
        const Json& n = g["nodes"][node];
        if (!n.contains("extensions") || !n["extensions"].contains("KHR_lights_punctual")) continue;
        const std::size_t index =
            n["extensions"]["KHR_lights_punctual"].value("light", defs.size());
        if (index >= defs.size())
            throw SceneError(name + ": nodes[" + std::to_string(node) + "]: no such light");
        const Json& l = defs[index];
        const std::string what = "KHR_lights_punctual.lights[" + std::to_string(index) + "]";
        const std::vector<double> c = l.contains("color")
                                          ? numbersOf(l["color"], 3, what + ".color", name)
                                          : std::vector<double>{1, 1, 1};
        const glm::vec3 color{float(c[0]), float(c[1]), float(c[2])};
        if (!(c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && std::isfinite(float(c[0] + c[1] + c[2]))))
            throw SceneError(name + ": " + what + ".color: expected finite components >= 0");
        // glTF's ranges: intensity >= 0, range > 0, 0 <= inner < outer <= pi / 2; in float.
        const auto number = [&](const Json& j, const char* key, double fallback, double lo,
                                double hi) {
            const double v = j.contains(key) ? j[key].get<double>() : fallback;
            if (!(v >= lo && v <= hi))
                throw SceneError(name + ": " + what + "." + key + ": expected a number in [" +
                                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
            return v;
        };
        const float intensity = float(number(l, "intensity", 1.0, 0.0, 1e30));
        const float range = float(number(l, "range", 0.0, 0.0, 1e30));
        const glm::vec3 position(world * glm::dvec4(0, 0, 0, 1));
        const glm::dvec3 axis(world * glm::dvec4(0, 0, -1, 0));
        if (!(glm::length(axis) > 0.0) || !std::isfinite(position.x + position.y + position.z))
            throw SceneError(name + ": nodes[" + std::to_string(node) +
                             "]: the light's node transform is degenerate (a zero scale?)");
        const glm::vec3 direction(glm::normalize(axis));
        const std::string type = l.value("type", "");
        if (type == "point") {
            lights.points.push_back({position, color, intensity, range});
        } else if (type == "spot") {
            const Json spot = l.value("spot", Json::object());
            const double outer = number(spot, "outerConeAngle", M_PI / 4, 0.0, M_PI / 2);
            const double inner = number(spot, "innerConeAngle", 0.0, 0.0, M_PI / 2);
            if (!(inner < outer))
                throw SceneError(name + ": " + what +
                                 ".spot: innerConeAngle must be less than outerConeAngle");
            lights.spots.push_back({position, direction, color, intensity, range,
                                    float(std::cos(inner)), float(std::cos(outer))});
        } else if (type == "directional") {
            lights.directionals.push_back({direction, color, intensity});
        } else {
            throw SceneError(name + ": " + what + ".type: expected point, spot or directional");
        }
    }
}

// The textures of the document's material `json` (at `key`) in each role, into `common` and,
// for the metallic-roughness one, `metallicRoughness`; a texture whose image an extension
// provides, or that reads a set past TEXCOORD_1, is left out and named in `ignored`.
void gltfTextures(const Json& json, const std::string& key, bool unlit, GltfTextures& textures,
                  std::set<std::string>& ignored, MaterialBase& common,
                  TextureSlot& metallicRoughness) {
    if (!json.is_object()) return;
    const Json none = Json::object();
    const Json& pbr = json.value("pbrMetallicRoughness", none);
    const std::tuple<TextureRole, const Json&, const char*, TextureSlot&> roles[] = {
        {TextureRole::BaseColor, pbr, ".pbrMetallicRoughness.baseColorTexture",
         common.baseColorTexture},
        {TextureRole::Emissive, json, ".emissiveTexture", common.emissiveTexture},
        {TextureRole::MetallicRoughness, pbr, ".pbrMetallicRoughness.metallicRoughnessTexture",
         metallicRoughness}};
    for (const auto& [role, parent, path, slot] : roles) {
        const std::string name = std::string(path).substr(std::string(path).rfind('.') + 1);
        if (!parent.contains(name)) continue;
        // KHR_materials_unlit has no metallic or roughness: not even decoded.
        if (unlit && role == TextureRole::MetallicRoughness) {
            ignored.insert("metallic-roughness textures of unlit materials");
            continue;
        }
        const std::optional<GltfTextures::Bound> b =
            textures.read(parent[name], roleEncoding(role), key + path);
        if (!b) {
            ignored.insert("textures whose image an extension provides");
        } else if (b->texCoord >= std::size_t(kUvSets)) {
            ignored.insert("textures reading TEXCOORD_2 or above");
        } else {
            if (role == TextureRole::MetallicRoughness && !fitsMetallicRoughness(*b->slot.texture))
                throw SceneError(key + path + ": " + b->slot.source +
                                 ": a metallic-roughness texture's channels must lie in [0, 1]");
            slot = b->slot;
            slot.texCoord = int(b->texCoord);
        }
    }
    for (const auto& [texture, what] : {std::pair{"normalTexture", "normal textures"},
                                        {"occlusionTexture", "occlusion textures"}})
        if (json.contains(texture)) ignored.insert(what);
}

// Assimp's material `m`, with the textures of the document's material `index` (its JSON
// `json`; none for Assimp's default material).
Material gltfMaterial(const aiMaterial& m, unsigned assimpIndex, std::optional<std::size_t> index,
                      const Json& json, GltfTextures& textures, std::set<std::string>& ignored) {
    aiColor4D base(1.0f, 1.0f, 1.0f, 1.0f);
    if (m.Get(AI_MATKEY_BASE_COLOR, base) != AI_SUCCESS) m.Get(AI_MATKEY_COLOR_DIFFUSE, base);
    aiColor3D emissive(0.0f, 0.0f, 0.0f);
    m.Get(AI_MATKEY_COLOR_EMISSIVE, emissive);
    float metallic = 1.0f, roughness = 1.0f, cutoff = 0.5f;  // glTF's defaults
    m.Get(AI_MATKEY_METALLIC_FACTOR, metallic);
    m.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness);
    m.Get(AI_MATKEY_GLTF_ALPHACUTOFF, cutoff);
    int twoSided = 0, shading = 0;
    m.Get(AI_MATKEY_TWOSIDED, twoSided);
    m.Get(AI_MATKEY_SHADING_MODEL, shading);
    aiString modeName;
    const std::string mode =
        m.Get(AI_MATKEY_GLTF_ALPHAMODE, modeName) == AI_SUCCESS ? modeName.C_Str() : "OPAQUE";
    MaterialBase common;
    TextureSlot metallicRoughness;
    gltfTextures(json, "materials[" + std::to_string(index.value_or(0)) + "]",
                 shading == aiShadingMode_Unlit, textures, ignored, common, metallicRoughness);
    aiString materialName;
    common.name = m.Get(AI_MATKEY_NAME, materialName) == AI_SUCCESS && materialName.length > 0
                      ? materialName.C_Str()
                      : "material " + std::to_string(index ? *index : assimpIndex);
    common.cull = twoSided ? CullMode::None : CullMode::Back;
    // OPAQUE ignores alpha; MASK is opaque at or above the cutoff and absent below it, per
    // fragment; BLEND blends.
    const float a = std::clamp(base.a, 0.0f, 1.0f);
    if (mode == "BLEND") {
        common.alpha.value = a;
    } else if (mode == "MASK") {
        common.alphaMode = AlphaMode::Mask;
        common.alpha.value = a;
        common.alphaCutoff = std::max(cutoff, 0.0f);  // above 1 discards every fragment
    }
    const glm::vec3 color(std::max(base.r, 0.0f), std::max(base.g, 0.0f), std::max(base.b, 0.0f));
    const glm::vec3 glow(std::max(emissive.r, 0.0f), std::max(emissive.g, 0.0f),
                         std::max(emissive.b, 0.0f));
    if (shading == aiShadingMode_Unlit) {
        UnlitMaterial u;
        static_cast<MaterialBase&>(u) = common;
        u.color = color;
        u.emissive = glow;
        return u;
    }
    PbrMaterial p;
    static_cast<MaterialBase&>(p) = common;
    p.color = color;
    p.emissive = glow;
    p.metallic = std::clamp(metallic, 0.0f, 1.0f);
    p.roughness = std::clamp(roughness, 0.0f, 1.0f);
    p.metallicRoughnessTexture = metallicRoughness;
    return p;
}

Mesh toMesh(const aiMesh& m, std::array<std::vector<glm::vec2>, kUvSets> uvs,
            std::set<std::string>& ignored) {
    Mesh mesh;
    mesh.positions.reserve(m.mNumVertices);
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
        const aiVector3D& p = m.mVertices[v];
        mesh.positions.emplace_back(p.x, p.y, p.z);
        if (m.mNormals)
            mesh.normals.emplace_back(m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z);
    }
    mesh.uvs = std::move(uvs[0]);
    mesh.uvs1 = std::move(uvs[1]);
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
        // Triangulated faces have three indices; a degenerate one from a short strip or fan
        // (refused before Assimp, by gltf_file.h) would have fewer.
        if (m.mFaces[f].mNumIndices != 3) continue;
        for (unsigned k = 0; k < 3; ++k) mesh.indices.push_back(m.mFaces[f].mIndices[k]);
    }
    if (m.HasVertexColors(0)) ignored.insert("vertex colours");
    if (m.mNumBones > 0) ignored.insert("skins (meshes are in their bind pose)");
    if (m.mNumAnimMeshes > 0) ignored.insert("morph targets");
    return mesh;
}

// A camera that frames every object: looking down -Z at the centre of their bounds, 45 degrees
// vertically, the planes just outside the bounding sphere.
void frameEverything(Scene& scene) {
    glm::dvec3 lo(INFINITY), hi(-INFINITY);
    for (const SceneObject& o : scene.objects)
        for (const glm::vec3& p : scene.meshes[o.mesh].positions) {
            const glm::dvec3 w(glm::dmat4(o.worldFromObject) * glm::dvec4(p, 1.0));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    if (!(lo.x <= hi.x)) lo = hi = glm::dvec3(0.0);
    const glm::dvec3 centre = 0.5 * (lo + hi);
    const double radius = std::max(0.5 * glm::length(hi - lo), 1e-3);
    const double distance = radius / std::sin(glm::radians(22.5));
    Camera& c = scene.camera;
    c.pose = {glm::vec3(centre + glm::dvec3(0, 0, distance)), glm::vec3(centre), {0, 1, 0}};
    c.fovYDegrees = 45.0f;
    c.nearPlane = float(std::max(distance - 1.1 * radius, distance * 1e-3));
    c.farPlane = float(distance + 1.1 * radius);
}

// The scene of the file read as `d`.
Scene loadGltf(const fs::path& file, GltfFile d, std::size_t cameraIndex, bool cameraGiven) {
    const std::string name = file.string();
    const Json& g = d.json;
    const Json required = g.value("extensionsRequired", Json::array());
    if (!required.is_array()) throw SceneError(name + ": extensionsRequired: expected a list");
    for (const Json& e : required)
        if (!e.is_string() || !kSupportedRequired.count(e.get<std::string>()))
            throw SceneError(name + ": requires the extension " + e.dump() +
                             ", which oitref does not implement");
    checkGltfFile(d, file);

    GltfData data(d, file);
    // Triangles as the file orders them: no vertex joining, no generated normals (glTF's
    // meshes without normals are flat, as oitref's are).
    const AssimpFile read(file, std::move(d.bytes),
                          aiProcess_Triangulate | aiProcess_SortByPType |
                              aiProcess_ValidateDataStructure,
                          FileNames::Uris);
    const aiScene& ai = read.scene();
    Scene scene;
    scene.name = file.stem().string();
    scene.source = name;
    scene.summary = "glTF scene " + file.filename().string();
    std::set<std::string> ignored;
    // Textures need to know which of the document's materials and primitives Assimp's are.
    std::optional<GltfMatch> match;
    if (!g.value("textures", Json::array()).empty()) {
        std::string why;
        match = matchAssimp(ai, g, data, why);
        if (!match) ignored.insert("textures (" + why + ")");
    }
    GltfTextures textures(data, g);
    const Json materials = g.value("materials", Json::array());
    for (unsigned i = 0; i < ai.mNumMaterials; ++i) {
        const std::optional<std::size_t> document =
            match ? match->materials[i] : std::optional<std::size_t>();
        scene.materials.push_back(gltfMaterial(*ai.mMaterials[i], i, document,
                                               document ? materials.at(*document) : Json(),
                                               textures, ignored));
    }
    if (scene.materials.empty()) scene.materials.push_back(PbrMaterial{});
    std::map<unsigned, std::size_t> meshOf;
    const auto visit = [&](auto& self, const aiNode& node, const glm::mat4& parent) -> void {
        const glm::mat4 world = parent * toGlm(node.mTransformation);
        for (unsigned i = 0; i < node.mNumMeshes; ++i) {
            const unsigned index = node.mMeshes[i];
            const aiMesh& m = *ai.mMeshes[index];
            if (m.mPrimitiveTypes != aiPrimitiveType_TRIANGLE) {
                ignored.insert("points and lines");
                continue;
            }
            if (!meshOf.count(index)) {
                const std::uint32_t material = std::min<std::uint32_t>(
                    m.mMaterialIndex, std::uint32_t(scene.materials.size() - 1));
                // Only the sets a textured material reads, from the document's accessors:
                // Assimp 5.2 stores 1 - v, which loses v's low bits below 0.5, and a GPU
                // samples at the file's own.
                std::array<std::vector<glm::vec2>, kUvSets> uvs;
                for (int k = 0; k < kUvSets; ++k) {
                    const bool reads = std::visit([&](const auto& v) { return readsUvSet(v, k); },
                                                  scene.materials[material]);
                    if (!reads) continue;
                    const GltfMatch::Primitive& at = match->meshes[index];
                    const Json& attributes = g.at("meshes")
                                                 .at(at.mesh)
                                                 .at("primitives")
                                                 .at(at.primitive)
                                                 .at("attributes");
                    const std::string set = "TEXCOORD_" + std::to_string(k);
                    if (!attributes.contains(set))
                        throw SceneError(name + ": " + at.key + ": its material '" +
                                         base(scene.materials[material]).name +
                                         "' has a texture that reads " + set +
                                         ", which the primitive does not have");
                    uvs[std::size_t(k)] = data.texcoords(attributes[set].get<std::size_t>(),
                                                         at.key + ".attributes." + set);
                }
                scene.meshes.push_back(toMesh(m, std::move(uvs), ignored));
                checkMesh(scene.meshes.back(), name + ": mesh " + std::to_string(index));
                meshOf[index] = scene.meshes.size() - 1;
            }
            SceneObject o;
            o.name = node.mName.length > 0 ? node.mName.C_Str() : "node";
            o.mesh = meshOf[index];
            o.material = std::min<std::uint32_t>(m.mMaterialIndex,
                                                 std::uint32_t(scene.materials.size() - 1));
            o.worldFromObject = world;
            o.objectId = std::uint32_t(scene.objects.size());
            scene.objects.push_back(std::move(o));
        }
        for (unsigned i = 0; i < node.mNumChildren; ++i) self(self, *node.mChildren[i], world);
    };
    visit(visit, *ai.mRootNode, glm::mat4(1.0f));
    // As a JSON scene without objects is refused: a file that can only pass is a mistake.
    if (scene.objects.empty())
        throw SceneError(name + ": nothing to draw: " +
                         (ignored.count("points and lines")
                              ? std::string("the scene's meshes hold only points and lines")
                              : std::string("no node of the scene has a mesh")));
    if (ai.mNumAnimations > 0) ignored.insert("animations (the scene is in its rest pose)");
    if (const Json used = g.value("extensionsUsed", Json::array()); used.is_array())
        for (const Json& e : used)
            if (e.is_string() && !kSupportedRequired.count(e.get<std::string>()))
                ignored.insert("the extension " + e.get<std::string>());

    if (g.contains("extras") && g["extras"].contains("oitref")) {
        if (cameraGiven)
            throw SceneError(name + ": camera=N: an exported frame has its own camera");
        const Json& frame = g["extras"]["oitref"];
        // The described textures are files beside the document, under its folder's rule.
        std::map<std::tuple<std::string, bool, TextureEncoding>, std::shared_ptr<const Texture>>
            described;
        const auto texture = [&](const JsonReader& image, bool mipmaps, TextureEncoding encoding) {
            const std::string uri = image.string();
            const auto key = std::tuple(uri, mipmaps, encoding);
            auto it = described.find(key);
            if (it != described.end()) return it->second;
            try {
                const fs::path path = resolveReference(file, uri, "image", name);
                return described[key] = readTextureFile(path, encoding, mipmaps);
            } catch (const SceneError& e) {
                image.fail(e.what());
            }
        };
        applyFrameDescription(JsonReader(frame, "extras.oitref", name), scene, texture);
    } else {
        const auto placed = placedNodes(g, name);
        if (!readCamera(g, placed, cameraIndex, scene.camera, name)) {
            if (cameraGiven)
                throw SceneError(
                    name + ": camera=" + std::to_string(cameraIndex) + ": the file has " +
                    std::to_string(g.value("cameras", Json::array()).size()) + " cameras");
            frameEverything(scene);
        }
        readLights(g, placed, scene.lights, name);
        // Without lights a lit material would be black: a light from the camera, of intensity
        // pi so that a white Lambert surface facing it is 1.
        if (scene.lights.points.empty() && scene.lights.spots.empty() &&
            scene.lights.directionals.empty()) {
            const View v = scene.view(0);
            const glm::vec3 forward = -glm::vec3(glm::inverse(v.viewFromWorld)[2]);
            scene.lights.directionals.push_back(
                {glm::normalize(forward), glm::vec3(1.0f), float(M_PI)});
        }
    }
    if (!ignored.empty()) {
        std::string list;
        for (const std::string& i : ignored) list += (list.empty() ? "" : ", ") + i;
        scene.warnings.push_back(name + ": left out: " + list);
    }
    return scene;
}

}  // namespace

bool isGltfPath(std::string_view path) {
    return path.ends_with(".gltf") || path.ends_with(".glb");
}

Scene loadGltfScene(const fs::path& file,
                    const std::vector<std::pair<std::string, std::string>>& parameters) {
    const std::string name = file.string();
    std::size_t cameraIndex = 0;
    bool cameraGiven = false;
    for (const auto& [key, value] : parameters) {
        if (key != "camera")
            throw SceneError(name + ": unknown parameter '" + key +
                             "' (a glTF scene takes camera=N)");
        char* end = nullptr;
        const unsigned long n = std::strtoul(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || n > 1'000'000)
            throw SceneError(name + ": camera=" + value + ": expected a camera index");
        cameraIndex = n;
        cameraGiven = true;
    }
    GltfFile d = readGltfFile(file);
    if (!d.json.is_object())
        throw SceneError(name + ": not a glTF document (expected a JSON object)");
    try {
        return loadGltf(file, std::move(d), cameraIndex, cameraGiven);
    } catch (const Json::exception& e) {
        // A member of the wrong type where the loader reads it (a string for a number, ...).
        throw SceneError(name + ": malformed glTF: " + e.what());
    }
}

}  // namespace oitref
