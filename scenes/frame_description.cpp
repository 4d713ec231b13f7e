// Writing and reading the exact description of a frame (frame_description.h). Every float goes
// out as a JSON double and comes back as the same float, so nothing is rounded on the way.
#include "frame_description.h"

#include "material_reader.h"
#include "texture_file.h"

#include "raster/limits.h"
#include "raster/projection.h"

#include <algorithm>
#include <array>
#include <climits>
#include <string>

namespace oitref {

namespace {

constexpr int kVersion = 1;

// The alpha programs' names, as the scene format spells them.
constexpr std::array<std::pair<AlphaProgram::Kind, const char*>, 6> kAlphaKinds{{
    {AlphaProgram::Kind::Constant, "constant"},
    {AlphaProgram::Kind::ViewDepthFade, "view-depth-fade"},
    {AlphaProgram::Kind::ScreenLens, "lens"},
    {AlphaProgram::Kind::LensDepthFade, "lens-depth-fade"},
    {AlphaProgram::Kind::Fresnel, "fresnel"},
    {AlphaProgram::Kind::WorldBox, "box"},
}};

constexpr std::array<std::pair<CullMode, const char*>, 3> kCullModes{
    {{CullMode::Back, "back"}, {CullMode::Front, "front"}, {CullMode::None, "none"}}};

// Every field of the program, whatever its kind: one layout to write and read.
Json describeAlpha(const AlphaProgram& a) {
    const char* kind = "constant";
    for (const auto& [k, name] : kAlphaKinds)
        if (k == a.kind) kind = name;
    return {{"kind", kind},
            {"value", double(a.value)},
            {"near_depth", double(a.nearDepth)},
            {"far_depth", double(a.farDepth)},
            {"near_alpha", double(a.nearAlpha)},
            {"far_alpha", double(a.farAlpha)},
            {"lens_center", vectorJson(a.lensCenter)},
            {"lens_radius", double(a.lensRadius)},
            {"lens_feather", double(a.lensFeather)},
            {"lens_alpha", double(a.lensAlpha)},
            {"fade_distance", double(a.fadeDistance)},
            {"box_min", vectorJson(a.boxMin)},
            {"box_max", vectorJson(a.boxMax)},
            {"outside_alpha", double(a.outsideAlpha)}};
}

AlphaProgram readAlpha(JsonReader r) {
    AlphaProgram a;
    const std::string kind = r.at("kind").string();
    bool known = false;
    for (const auto& [k, name] : kAlphaKinds)
        if (kind == name) a.kind = k, known = true;
    if (!known) r.at("kind").fail("unknown alpha program \"" + kind + "\"");
    a.value = r.at("value").number();
    a.nearDepth = r.at("near_depth").number();
    a.farDepth = r.at("far_depth").number();
    a.nearAlpha = r.at("near_alpha").number();
    a.farAlpha = r.at("far_alpha").number();
    a.lensCenter = r.at("lens_center").vec<2>();
    a.lensRadius = r.at("lens_radius").number();
    a.lensFeather = r.at("lens_feather").number();
    a.lensAlpha = r.at("lens_alpha").number();
    a.fadeDistance = r.at("fade_distance").number();
    a.boxMin = r.at("box_min").vec<3>();
    a.boxMax = r.at("box_max").vec<3>();
    a.outsideAlpha = r.at("outside_alpha").number();
    r.finish();
    return a;
}

const char* modelName(const Material& m) {
    switch (m.index()) {
    case 0: return "unlit";
    case 1: return "lambert";
    case 2: return "blinn-phong";
    default: return "pbr";
    }
}

Json describeMaterial(const Material& material, const TextureFileNames& textures) {
    const MaterialBase& b = base(material);
    const char* cull = "back";
    for (const auto& [c, name] : kCullModes)
        if (c == b.cull) cull = name;
    Json j = {{"name", b.name},
              {"model", modelName(material)},
              {"cull", cull},
              {"alpha_mode", std::string(alphaModeName(b.alphaMode))},
              {"alpha_cutoff", double(b.alphaCutoff)},
              {"alpha", describeAlpha(b.alpha)}};
    forEachTexture(material, [&](TextureRole role, const TextureSlot& t) {
        const auto names = textures.find(t.texture.get());
        if (names != textures.end())
            j[std::string(textureKey(role))] = {
                {"levels", names->second},
                {"encoding", std::string(encodingName(roleEncoding(role)))},
                {"tex_coord", t.texCoord},
                {"sampler", samplerJson(t.sampler)},
                {"transform", transformJson(t.transform)}};
    });
    std::visit(
        [&]<class M>(const M& m) {
            j["color"] = vectorJson(m.color);
            j["emissive"] = vectorJson(m.emissive);
            if constexpr (std::is_same_v<M, BlinnPhongMaterial>) {
                j["specular"] = vectorJson(m.specular);
                j["shininess"] = double(m.shininess);
            }
            if constexpr (std::is_same_v<M, PbrMaterial>) {
                j["roughness"] = double(m.roughness);
                j["metallic"] = double(m.metallic);
            }
        },
        material);
    return j;
}

// A described texture in `role`: its level files (level 0 read, the chain built again and held
// to the count described), the role's encoding, the coordinate set, the sampler and the
// transform.
TextureSlot readTexture(JsonReader r, TextureRole role, const DescribedTextureReader& read) {
    TextureSlot slot;
    const TextureEncoding encoding = roleEncoding(role);
    if (r.at("encoding").string() != encodingName(encoding))
        r.at("encoding")
            .fail("expected \"" + std::string(encodingName(encoding)) +
                  "\", the encoding glTF gives this texture");
    JsonReader levels = r.at("levels");
    if (levels.size() == 0) levels.fail("expected the file of level 0 at least");
    slot.texture = read(levels.element(0), levels.size() > 1, encoding);
    slot.source = levels.element(0).string();
    const Texture& t = *slot.texture;
    if (levels.size() != std::size_t(t.levels()))
        levels.fail(std::to_string(levels.size()) + " levels; the full chain of " + slot.source +
                    " has " + std::to_string(fullMipLevels(t.width(0), t.height(0))) +
                    " (or give level 0 alone)");
    for (std::size_t l = 1; l < levels.size(); ++l) levels.element(l).string();
    slot.texCoord = r.integer("tex_coord", 0, 0, kUvSets - 1);
    if (role == TextureRole::MetallicRoughness && !fitsMetallicRoughness(t))
        levels.element(0).fail("a metallic-roughness texture's channels must lie in [0, 1]");
    slot.sampler = readSampler(r.at("sampler"));
    slot.transform = readTransform(r.at("transform"));
    r.finish();
    return slot;
}

Material readMaterial(JsonReader r, const DescribedTextureReader& textures) {
    MaterialBase common;
    common.name = r.at("name").string();
    const std::string cull = r.at("cull").string();
    bool known = false;
    for (const auto& [c, name] : kCullModes)
        if (cull == name) common.cull = c, known = true;
    if (!known) r.at("cull").fail("unknown cull mode \"" + cull + "\"");
    if (std::optional<JsonReader> mode = r.find("alpha_mode")) {
        const std::string name = mode->string();
        bool knownMode = false;
        for (const AlphaMode m : {AlphaMode::Blend, AlphaMode::Mask, AlphaMode::Opaque})
            if (name == alphaModeName(m)) common.alphaMode = m, knownMode = true;
        if (!knownMode) mode->fail("unknown alpha mode \"" + name + "\"");
    }
    common.alphaCutoff = r.at("alpha_cutoff").number();
    if (std::optional<JsonReader> t = r.find(textureKey(TextureRole::BaseColor)))
        common.baseColorTexture = readTexture(*t, TextureRole::BaseColor, textures);
    if (std::optional<JsonReader> t = r.find(textureKey(TextureRole::Emissive)))
        common.emissiveTexture = readTexture(*t, TextureRole::Emissive, textures);
    common.alpha = readAlpha(r.at("alpha"));
    const std::string model = r.at("model").string();
    const glm::vec3 color = r.at("color").vec<3>(), emissive = r.at("emissive").vec<3>();
    const auto make = [&]<class M>(M m) {
        static_cast<MaterialBase&>(m) = common;
        m.color = color;
        m.emissive = emissive;
        return m;
    };
    Material out;
    if (model == "unlit") {
        out = make(UnlitMaterial{});
    } else if (model == "lambert") {
        out = make(LambertMaterial{});
    } else if (model == "blinn-phong") {
        BlinnPhongMaterial m = make(BlinnPhongMaterial{});
        m.specular = r.at("specular").vec<3>();
        m.shininess = r.at("shininess").number();
        out = m;
    } else if (model == "pbr") {
        PbrMaterial m = make(PbrMaterial{});
        m.roughness = r.at("roughness").number();
        m.metallic = r.at("metallic").number();
        if (std::optional<JsonReader> t = r.find(textureKey(TextureRole::MetallicRoughness)))
            m.metallicRoughnessTexture = readTexture(*t, TextureRole::MetallicRoughness, textures);
        out = m;
    } else {
        r.at("model").fail("unknown material model \"" + model + "\"");
    }
    r.finish();
    return out;
}

Json describeLights(const LightSet& l) {
    Json points = Json::array(), spots = Json::array(), directionals = Json::array();
    for (const PointLight& p : l.points)
        points.push_back({{"position", vectorJson(p.position)},
                          {"color", vectorJson(p.color)},
                          {"intensity", double(p.intensity)},
                          {"range", double(p.range)}});
    for (const SpotLight& s : l.spots)
        spots.push_back({{"position", vectorJson(s.position)},
                         {"direction", vectorJson(s.direction)},
                         {"color", vectorJson(s.color)},
                         {"intensity", double(s.intensity)},
                         {"range", double(s.range)},
                         {"cos_inner", double(s.cosInner)},
                         {"cos_outer", double(s.cosOuter)}});
    for (const DirectionalLight& d : l.directionals)
        directionals.push_back({{"direction", vectorJson(d.direction)},
                                {"color", vectorJson(d.color)},
                                {"intensity", double(d.intensity)}});
    return {{"ambient", vectorJson(l.ambient)},
            {"point", points},
            {"spot", spots},
            {"directional", directionals}};
}

LightSet readLights(JsonReader r) {
    LightSet l;
    l.ambient = r.at("ambient").vec<3>();
    JsonReader points = r.at("point"), spots = r.at("spot"), dirs = r.at("directional");
    for (std::size_t i = 0; i < points.size(); ++i) {
        JsonReader p = points.element(i);
        l.points.push_back({p.at("position").vec<3>(), p.at("color").vec<3>(),
                            p.at("intensity").number(), p.at("range").number()});
        p.finish();
    }
    for (std::size_t i = 0; i < spots.size(); ++i) {
        JsonReader s = spots.element(i);
        l.spots.push_back({s.at("position").vec<3>(), s.at("direction").vec<3>(),
                           s.at("color").vec<3>(), s.at("intensity").number(),
                           s.at("range").number(), s.at("cos_inner").number(),
                           s.at("cos_outer").number()});
        s.finish();
    }
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        JsonReader d = dirs.element(i);
        l.directionals.push_back(
            {d.at("direction").vec<3>(), d.at("color").vec<3>(), d.at("intensity").number()});
        d.finish();
    }
    r.finish();
    return l;
}

}  // namespace

Json matrixJson(const glm::mat4& m) {
    Json a = Json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) a.push_back(double(m[c][r]));
    return a;
}

Json describeFrame(const Scene& scene, int frame, const std::vector<std::size_t>& meshOfDraw,
                   const TextureFileNames& textures) {
    const View view = scene.view(frame);
    const glm::mat4 clipFromWorld = view.clipFromWorld();
    Json draws = Json::array();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        // The product the pipeline forms, in double (docs/pipeline.md "Arithmetic").
        const glm::mat4 clipFromObject(
            glm::dmat4(view.clipFromView) *
            (glm::dmat4(view.viewFromWorld) * glm::dmat4(o.worldFromObject)));
        draws.push_back({{"name", o.name},
                         {"object_id", o.objectId},
                         {"mesh", meshOfDraw.at(i)},
                         {"material", o.material},
                         {"triangles", scene.meshes.at(o.mesh).triangleCount()},
                         {"world_from_object", matrixJson(o.worldFromObject)},
                         {"clip_from_object", matrixJson(clipFromObject)}});
    }
    Json materials = Json::array();
    for (const Material& m : scene.materials) materials.push_back(describeMaterial(m, textures));
    const ProjectionDepth::Kind projection = projectionDepth(glm::dmat4(view.clipFromView)).kind;
    return {
        {"format", "oitref-frame"},
        {"version", kVersion},
        {"scene", scene.name},
        {"source", scene.source},
        {"frame", frame},
        {"viewport", {{"width", view.width}, {"height", view.height}}},
        {"conventions",
         {{"clip_space", "OpenGL: x, y, z in [-w, w]; matrices column-major, column vectors"},
          {"window", "x_w = (x_ndc / 2 + 1/2) width, y_w = (1/2 - y_ndc / 2) height: row 0 "
                     "is the top row (a glReadPixels read-back is bottom-up: --flip-y)"},
          {"window_depth", "z_ndc / 2 + 1/2, clamped to [0, 1]; less is nearer"},
          {"pixel_centre", "(x + 1/2, y + 1/2)"},
          {"fill_rule", "top-left, on 8 sub-pixel bits (round to nearest even)"},
          {"front_face", "counter-clockwise in NDC; cull as each material says"},
          {"order", "surfaces along a pixel by (window depth, draw index, primitive index); "
                    "primitive index = triangle index in its mesh's index buffer"},
          {"colour", "linear, premultiplied RGBA; composite over the background"},
          {"projection", projection == ProjectionDepth::Kind::Perspective    ? "perspective"
                         : projection == ProjectionDepth::Kind::Orthographic ? "orthographic"
                                                                             : "general"}}},
        {"background", vectorJson(scene.background)},
        {"camera",
         {{"view_from_world", matrixJson(view.viewFromWorld)},
          {"clip_from_view", matrixJson(view.clipFromView)},
          {"clip_from_world", matrixJson(clipFromWorld)},
          {"eye", vectorJson(view.eyeWorld())}}},
        {"draws", draws},
        {"materials", materials},
        {"lights", describeLights(scene.lights)},
    };
}

void applyFrameDescription(JsonReader r, Scene& scene, const DescribedTextureReader& textures) {
    if (r.at("format").string() != "oitref-frame") r.at("format").fail("expected \"oitref-frame\"");
    if (r.at("version").integer(kVersion, kVersion) != kVersion) r.at("version").fail("unknown");
    // Informational members: what the file says of itself.
    for (const char* key : {"scene", "source", "frame", "conventions"}) r.find(key);
    JsonReader viewport = r.at("viewport");
    scene.camera.width = viewport.at("width").integer(1, limits::kMaxViewport);
    scene.camera.height = viewport.at("height").integer(1, limits::kMaxViewport);
    viewport.finish();
    JsonReader camera = r.at("camera");
    scene.camera.explicitMatrices = true;
    scene.camera.viewFromWorld = camera.at("view_from_world").matrix();
    scene.camera.clipFromView = camera.at("clip_from_view").matrix();
    camera.find("clip_from_world");
    camera.find("eye");
    camera.finish();
    scene.cameraPath.clear();
    scene.background = r.at("background").vec<4>();
    JsonReader materials = r.at("materials");
    scene.materials.clear();
    for (std::size_t i = 0; i < materials.size(); ++i)
        scene.materials.push_back(readMaterial(materials.element(i), textures));
    JsonReader draws = r.at("draws");
    if (draws.size() != scene.objects.size())
        draws.fail("describes " + std::to_string(draws.size()) + " draws, but the file has " +
                   std::to_string(scene.objects.size()));
    for (std::size_t i = 0; i < draws.size(); ++i) {
        JsonReader d = draws.element(i);
        SceneObject& o = scene.objects[i];
        // The draw must be the file's node i: its name and its exact matrix.
        if (d.at("name").string() != o.name)
            d.at("name").fail("is \"" + d.at("name").string() + "\", but the file's draw " +
                              std::to_string(i) + " is the node \"" + o.name + "\"");
        if (d.at("world_from_object").matrix() != o.worldFromObject)
            d.at("world_from_object").fail("differs from the matrix of the file's node");
        o.objectId = std::uint32_t(d.at("object_id").integer(0, INT32_MAX));
        o.material = std::uint32_t(
            d.at("material").integer(0, int(std::max<std::size_t>(scene.materials.size(), 1)) - 1));
        const auto triangles = std::size_t(d.at("triangles").integer(0, INT32_MAX));
        if (triangles != scene.meshes.at(o.mesh).triangleCount())
            d.at("triangles")
                .fail("the file's mesh of this draw has " +
                      std::to_string(scene.meshes.at(o.mesh).triangleCount()) + " triangles");
        d.at("mesh").integer(0, INT32_MAX);
        d.at("clip_from_object").matrix();
        d.finish();
    }
    scene.lights = readLights(r.at("lights"));
    r.finish();
}

}  // namespace oitref
