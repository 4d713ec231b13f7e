// Reading a material and its alpha program from JSON (material_reader.h).
#include "material_reader.h"

#include "memory_budget.h"
#include "scene_error.h"
#include "texture_file.h"
#include "texture_generators.h"

#include <array>

namespace oitref {

namespace {

// One of `values` by the name `nameOf` gives it, or a message listing the names.
template <class T, std::size_t N, class NameOf>
T named(JsonReader r, const std::array<T, N>& values, NameOf nameOf) {
    const std::string given = r.string();
    std::string known;
    for (const T value : values) {
        if (given == nameOf(value)) return value;
        known += (known.empty() ? "\"" : ", \"") + std::string(nameOf(value)) + "\"";
    }
    r.fail("expected " + known + ", got \"" + given + "\"");
}

constexpr std::array kFilters{TexelFilter::Nearest, TexelFilter::Linear};
constexpr std::array kMipmapModes{MipmapMode::Nearest, MipmapMode::Linear};
constexpr std::array kWrapModes{WrapMode::Repeat, WrapMode::MirroredRepeat, WrapMode::ClampToEdge};
constexpr std::array kAlphaModes{AlphaMode::Blend, AlphaMode::Mask, AlphaMode::Opaque};
constexpr std::array kEncodings{TextureEncoding::Srgb, TextureEncoding::Linear};

// The texture a `file` key names, read once per file, encoding and mip setting; a file that
// cannot be read fails with the key named.
std::shared_ptr<const Texture> textureFile(const JsonReader& file,
                                           std::optional<TextureEncoding> encoding, bool mipmaps,
                                           TextureFiles& files) {
    const std::filesystem::path path = files.resolve(file);
    const std::string key = path.string() + "|" +
                            (encoding ? std::string(encodingName(*encoding)) : "default") +
                            (mipmaps ? "|mip" : "|one");
    auto it = files.loaded.find(key);
    if (it != files.loaded.end()) return it->second;
    try {
        const auto& t =
            files.loaded.emplace(key, readTextureFile(path, encoding, mipmaps)).first->second;
        chargeTextureMemory(files.bytes, *t, path.string());
        return t;
    } catch (const SceneError& e) {
        file.fail(e.what());
    }
}

// A texture: a file name (a string, or {"file": ...}) or a generated pattern
// ({"generate": "smoke", "size": 256, "seed": 1}), with its encoding (`fallback` where the
// file's is not given), mip chain and sampler.
TextureSlot readTextureSlot(JsonReader& r, std::optional<TextureEncoding> fallback,
                            TextureFiles& files) {
    TextureSlot slot;
    if (r.isString()) {
        slot.texture = textureFile(r, fallback, true, files);
        slot.source = r.string();
        return slot;
    }
    r.expectObject();
    const std::optional<JsonReader> file = r.find("file");
    const std::optional<JsonReader> generate = r.find("generate");
    if (bool(file) == bool(generate)) r.fail("give \"file\" or \"generate\", one of them");
    if (const std::optional<JsonReader> s = r.find("sampler")) slot.sampler = readSampler(*s);
    if (std::optional<JsonReader> t = r.find("transform")) slot.transform = readTransform(*t);
    slot.texCoord = r.integer("tex_coord", 0, 0, kUvSets - 1);
    if (file) {
        const std::optional<JsonReader> e = r.find("encoding");
        const std::optional<TextureEncoding> encoding =
            e ? std::optional(named(*e, kEncodings, encodingName)) : fallback;
        slot.texture = textureFile(*file, encoding, r.boolean("mipmaps", true), files);
        slot.source = file->string();
    } else {
        TexturePattern pattern{};
        const std::string name = generate->string();
        if (!patternFromName(name, pattern))
            generate->fail("expected \"checker\", \"smoke\" or \"leaf\", got \"" + name + "\"");
        const int size = r.integer("size", 256, 1, kMaxGeneratedTexture);
        const int seed = r.integer("seed", 1, 0, 1 << 30);
        const int cells = r.integer("cells", 8, 1, kMaxGeneratedTexture);
        // Its codes and chain, under the rule texture files follow (texture_file.h).
        const std::uint64_t bytes = std::uint64_t(size) * std::uint64_t(size) * 4 * 4 / 3;
        if (bytes > memoryAvailable() / 2)
            r.at("size").fail(std::to_string(size) + "x" + std::to_string(size) + " texels need " +
                              std::to_string(bytes >> 20) +
                              " MiB, more than half the memory budget (" +
                              std::to_string(memoryAvailable() >> 20) +
                              " MiB, docs/security.md \"Within the memory budget\")");
        slot.texture = generateTexture(pattern, size, std::uint32_t(seed), cells);
        // Where the slot's encoding is linear (a metallic-roughness texture), the pattern's
        // codes are read as linear values, with their chain built again as such.
        if (fallback == TextureEncoding::Linear) {
            const Texture& t = *slot.texture;
            slot.texture = std::make_shared<const Texture>(Texture::fromCodes(
                t.width(0), t.height(0), TexelFormat::Unorm8,
                std::vector<std::uint8_t>(t.codes(0).begin(), t.codes(0).end()), true));
        }
        try {
            chargeTextureMemory(files.bytes, *slot.texture, "generated " + name);
        } catch (const SceneError& e) {
            generate->fail(e.what());
        }
        slot.source = "generated " + name + " " + std::to_string(size) + "x" +
                      std::to_string(size) + " seed " + std::to_string(seed) +
                      (pattern == TexturePattern::Checker ? " cells " + std::to_string(cells) : "");
    }
    r.finish();
    return slot;
}

// A texture in `role`: by default sRGB for an 8-bit file in a colour role, linear for a
// metallic-roughness texture, whose channels must lie in [0, 1].
TextureSlot readTexture(JsonReader r, TextureRole role, TextureFiles& files) {
    const std::optional<TextureEncoding> fallback = role == TextureRole::MetallicRoughness
                                                        ? std::optional(TextureEncoding::Linear)
                                                        : std::nullopt;
    TextureSlot slot = readTextureSlot(r, fallback, files);
    if (role == TextureRole::MetallicRoughness && !fitsMetallicRoughness(*slot.texture))
        r.fail(slot.source + ": a metallic-roughness texture's channels must lie in [0, 1]");
    return slot;
}

// The alpha program: a number (constant), or an object whose `kind` names the program
// (shading/material.h AlphaProgram).
AlphaProgram readAlpha(JsonReader& r, glm::vec2 viewport) {
    AlphaProgram a;
    if (r.isNumber()) {
        a.value = r.unitInterval();
        return a;
    }
    const std::string kind = r.at("kind").string();
    if (kind == "constant") {
        a.value = r.at("value").unitInterval();
    } else if (kind == "view-depth-fade") {
        a.kind = AlphaProgram::Kind::ViewDepthFade;
        a.nearDepth = r.at("near_depth").number();
        a.farDepth = r.at("far_depth").number();
        a.nearAlpha = r.at("near_alpha").unitInterval();
        a.farAlpha = r.at("far_alpha").unitInterval();
    } else if (kind == "lens") {
        a.kind = AlphaProgram::Kind::ScreenLens;
        a.lensCenter = r.vec<2>("center", 0.5f * viewport);
        a.lensRadius = r.at("radius").positive();
        a.lensFeather = r.number("feather", 0.0f);
        if (a.lensFeather < 0.0f) r.at("feather").fail("expected a number >= 0");
        const std::optional<JsonReader> inside = r.find("inside_alpha");
        const std::optional<JsonReader> outside = r.find("outside_alpha");
        a.lensAlpha = inside ? inside->unitInterval() : 0.0f;
        a.value = outside ? outside->unitInterval() : 1.0f;
    } else if (kind == "lens-depth-fade") {
        a.kind = AlphaProgram::Kind::LensDepthFade;
        a.value = r.at("value").unitInterval();
        a.lensCenter = r.vec<2>("center", 0.5f * viewport);
        a.lensRadius = r.number("radius", 0.0f);
        if (a.lensRadius < 0.0f) r.at("radius").fail("expected a radius >= 0 (0: no lens)");
        a.fadeDistance = r.number("fade_distance", 0.0f);
        if (a.fadeDistance < 0.0f)
            r.at("fade_distance").fail("expected a distance >= 0 (0: no fade)");
    } else if (kind == "fresnel") {
        a.kind = AlphaProgram::Kind::Fresnel;
        a.value = r.at("value").unitInterval();
    } else if (kind == "box") {
        a.kind = AlphaProgram::Kind::WorldBox;
        a.boxMin = r.at("min").vec<3>();
        a.boxMax = r.at("max").vec<3>();
        if (glm::any(glm::greaterThan(a.boxMin, a.boxMax)))
            r.at("max").fail("expected max >= min on every axis");
        a.value = r.at("inside_alpha").unitInterval();
        const std::optional<JsonReader> outside = r.find("outside_alpha");
        a.outsideAlpha = outside ? outside->unitInterval() : 1.0f;
    } else {
        r.at("kind").fail("expected \"constant\", \"view-depth-fade\", \"lens\", "
                          "\"lens-depth-fade\", \"fresnel\" or \"box\", got \"" +
                          kind + "\"");
    }
    r.finish();
    return a;
}

}  // namespace

UvTransform readTransform(JsonReader r) {
    r.expectObject();
    const UvTransform t(r.vec<2>("offset", glm::vec2(0.0f)), r.number("rotation", 0.0f),
                        r.vec<2>("scale", glm::vec2(1.0f)));
    r.finish();
    return t;
}

Json samplerJson(const Sampler& s) {
    const auto name = [](std::string_view v) { return std::string(v); };
    return {{"mag_filter", name(filterName(s.magFilter))},
            {"min_filter", name(filterName(s.minFilter))},
            {"mipmap_mode", name(mipmapModeName(s.mipmapMode))},
            {"wrap_u", name(wrapModeName(s.wrapU))},
            {"wrap_v", name(wrapModeName(s.wrapV))},
            {"lod_bias", double(s.lodBias)},
            {"min_lod", double(s.minLod)},
            {"max_lod", double(s.maxLod)}};
}

Json transformJson(const UvTransform& t) {
    return {{"offset", {double(t.offset().x), double(t.offset().y)}},
            {"rotation", double(t.rotation())},
            {"scale", {double(t.scale().x), double(t.scale().y)}}};
}

Sampler readSampler(JsonReader r) {
    r.expectObject();
    Sampler s;
    if (std::optional<JsonReader> v = r.find("mag_filter"))
        s.magFilter = named(*v, kFilters, filterName);
    if (std::optional<JsonReader> v = r.find("min_filter"))
        s.minFilter = named(*v, kFilters, filterName);
    if (std::optional<JsonReader> v = r.find("mipmap_mode"))
        s.mipmapMode = named(*v, kMipmapModes, mipmapModeName);
    if (std::optional<JsonReader> v = r.find("wrap"))
        s.wrapU = s.wrapV = named(*v, kWrapModes, wrapModeName);
    if (std::optional<JsonReader> v = r.find("wrap_u"))
        s.wrapU = named(*v, kWrapModes, wrapModeName);
    if (std::optional<JsonReader> v = r.find("wrap_v"))
        s.wrapV = named(*v, kWrapModes, wrapModeName);
    if (std::optional<JsonReader> v = r.find("lod_bias")) {
        s.lodBias = v->number();
        if (std::abs(s.lodBias) > kMaxSamplerLodBias)
            v->fail("expected a bias within +-2 (maxSamplerLodBias)");
    }
    s.minLod = r.number("min_lod", s.minLod);
    s.maxLod = r.number("max_lod", s.maxLod);
    if (s.minLod < 0.0f) r.at("min_lod").fail("expected a level of detail >= 0");
    if (s.maxLod < s.minLod) r.at("max_lod").fail("expected max_lod >= min_lod");
    r.finish();
    return s;
}

Material readMaterial(JsonReader& r, const std::string& name, glm::vec2 viewport,
                      TextureFiles& textures) {
    const std::string model = r.string("model", "lambert");
    MaterialBase common;
    common.name = name;
    if (std::optional<JsonReader> a = r.find("alpha")) common.alpha = readAlpha(*a, viewport);
    const std::optional<JsonReader> cull = r.find("cull");
    const std::optional<JsonReader> twoSided = r.find("two_sided");
    if (cull && twoSided) r.fail("give cull or two_sided, not both");
    if (cull) {
        const std::string c = cull->string();
        if (c == "back")
            common.cull = CullMode::Back;
        else if (c == "front")
            common.cull = CullMode::Front;
        else if (c == "none")
            common.cull = CullMode::None;
        else
            cull->fail("expected \"back\", \"front\" or \"none\", got \"" + c + "\"");
    }
    if (twoSided && twoSided->boolean()) common.cull = CullMode::None;
    if (const std::optional<JsonReader> mode = r.find("alpha_mode"))
        common.alphaMode = named(*mode, kAlphaModes, alphaModeName);
    if (const std::optional<JsonReader> cutoff = r.find("alpha_cutoff"))
        common.alphaCutoff = cutoff->unitInterval();
    else if (common.alphaMode == AlphaMode::Mask)
        common.alphaCutoff = 0.5f;  // glTF's default
    if (std::optional<JsonReader> t = r.find(textureKey(TextureRole::BaseColor)))
        common.baseColorTexture = readTexture(*t, TextureRole::BaseColor, textures);
    if (std::optional<JsonReader> t = r.find(textureKey(TextureRole::Emissive)))
        common.emissiveTexture = readTexture(*t, TextureRole::Emissive, textures);
    const glm::vec3 color = r.color("color", glm::vec3(1.0f));
    const glm::vec3 emissive = r.color("emissive", glm::vec3(0.0f));
    Material out;
    // The fields every model has, on a material of type M.
    const auto make = [&]<class M>() {
        M m;
        static_cast<MaterialBase&>(m) = common;
        m.color = color;
        m.emissive = emissive;
        return m;
    };
    if (model == "blinn-phong") {
        BlinnPhongMaterial m = make.template operator()<BlinnPhongMaterial>();
        m.specular = r.color("specular", m.specular);
        m.shininess = r.positive("shininess", m.shininess);
        out = m;
    } else if (model == "lambert") {
        out = make.template operator()<LambertMaterial>();
    } else if (model == "unlit") {
        out = make.template operator()<UnlitMaterial>();
    } else if (model == "pbr") {
        PbrMaterial m = make.template operator()<PbrMaterial>();
        if (std::optional<JsonReader> rough = r.find("roughness"))
            m.roughness = rough->unitInterval();
        if (std::optional<JsonReader> metal = r.find("metallic"))
            m.metallic = metal->unitInterval();
        if (std::optional<JsonReader> t = r.find(textureKey(TextureRole::MetallicRoughness)))
            m.metallicRoughnessTexture = readTexture(*t, TextureRole::MetallicRoughness, textures);
        out = m;
    } else {
        r.at("model").fail("expected \"unlit\", \"lambert\", \"blinn-phong\" or \"pbr\", got \"" +
                           model + "\"");
    }
    if (model != "pbr")
        if (std::optional<JsonReader> t = r.find(textureKey(TextureRole::MetallicRoughness)))
            t->fail("the pbr model's only: a " + model + " material has no metallic or roughness");
    r.finish();
    return out;
}

}  // namespace oitref
