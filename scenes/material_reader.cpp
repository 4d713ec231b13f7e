// Reading a material and its alpha program from JSON (material_reader.h).
#include "material_reader.h"

namespace oitref {

namespace {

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

Material readMaterial(JsonReader& r, const std::string& name, glm::vec2 viewport) {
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
    if (const std::optional<JsonReader> cutoff = r.find("alpha_cutoff"))
        common.alphaCutoff = cutoff->unitInterval();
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
        out = m;
    } else {
        r.at("model").fail("expected \"unlit\", \"lambert\", \"blinn-phong\" or \"pbr\", got \"" +
                           model + "\"");
    }
    r.finish();
    return out;
}

}  // namespace oitref
