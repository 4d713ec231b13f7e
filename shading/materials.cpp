// Light evaluation of the Lambert, Blinn-Phong and physically based models for one fragment, for
// all the lights of a LightSet or the lights of a light-grid cell: lighting-inl.h's formulas in
// float; the bound of what they can return; and the texture coordinates' transform.
#include "material.h"

#include "light_grid.h"
#include "lighting.h"

#include <algorithm>
#include <cmath>

namespace oitref {

UvTransform::UvTransform(glm::vec2 o, float r, glm::vec2 s) : offset_(o), rotation_(r), scale_(s) {
    const double cosine = std::cos(double(r)), sine = std::sin(double(r));
    column0_ = {float(cosine * s.x), float(-sine * s.x)};
    column1_ = {float(sine * s.y), float(cosine * s.y)};
    identity_ = o == glm::vec2(0.0f) && r == 0.0f && s == glm::vec2(1.0f);
}

namespace {

const glm::vec3& ambientOf(const LightSet& lights) {
    return lights.ambient;
}
const glm::vec3& ambientOf(const LightCell& cell) {
    return cell.lights->ambient;
}

}  // namespace

using lighting::scalar;
using lighting::ScalarMath;
using lighting::surfaceOf;
using lighting::toGlm;

template <class Lights>
glm::vec3 evaluateLighting(const LambertMaterial&, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3&) {
    return toGlm(
        lighting::lambert<ScalarMath>(surfaceOf(s), scalar(position), lights, ambientOf(lights)));
}

template <class Lights>
glm::vec3 evaluateLighting(const BlinnPhongMaterial& m, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3& eye) {
    return toGlm(lighting::blinnPhong<ScalarMath>(m, surfaceOf(s), scalar(position), lights,
                                                  ambientOf(lights), eye));
}

template <class Lights>
glm::vec3 evaluateLighting(const PbrMaterial&, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3& eye) {
    return toGlm(
        lighting::pbr<ScalarMath>(surfaceOf(s), scalar(position), lights, ambientOf(lights), eye));
}

#define OITREF_LIGHTING(Model, Lights)                                                             \
    template glm::vec3 evaluateLighting(const Model&, const Surface&, const glm::vec3&,            \
                                        const Lights&, const glm::vec3&);
OITREF_LIGHTING(LambertMaterial, LightSet)
OITREF_LIGHTING(LambertMaterial, LightCell)
OITREF_LIGHTING(BlinnPhongMaterial, LightSet)
OITREF_LIGHTING(BlinnPhongMaterial, LightCell)
OITREF_LIGHTING(PbrMaterial, LightSet)
OITREF_LIGHTING(PbrMaterial, LightCell)
#undef OITREF_LIGHTING

namespace {

double largest(const glm::vec3& v) {
    return std::max({double(v.x), double(v.y), double(v.z), 0.0});
}

// Per unit of incident radiance, what a model's BRDF times the cosine can reach (lighting-inl.h):
// Lambert base / pi; Blinn-Phong adds specular (n + 8) / (8 pi), as cos(n, h)^n <= 1; GGX adds
// F D G / (4 n.l n.v) with F <= max(1, F0), D = a2 / (pi q^2) <= 1 / (pi a2) as q >= a2, and
// G / (4 n.l n.v) = 1 / (4 (n.v (1 - k) + k) (n.l (1 - k) + k)) <= 1 / (4 k^2) <= 16 as
// k >= 1/8.
double brdfBound(const LambertMaterial& m) {
    return largest(m.color) * kInvPi;
}
double brdfBound(const BlinnPhongMaterial& m) {
    return largest(m.color) * kInvPi +
           largest(m.specular) * (double(m.shininess) + 8.0) * (kInvPi / 8.0);
}
double brdfBound(const PbrMaterial& m) {
    const double alpha = std::max(double(m.roughness) * m.roughness, 1e-3);
    const double f = std::max({1.0, 0.04, largest(m.color)});
    return largest(m.color) * kInvPi + f * 16.0 / (M_PI * alpha * alpha);
}

}  // namespace

double radianceBound(const Material& material, const LightSet& lights) {
    // Incident radiance: a point or spot light's colour * intensity over the squared distance,
    // which lighting-inl.h keeps at 1e-8 or more; a directional light's colour * intensity.
    double incident = 0.0;
    for (const PointLight& l : lights.points) incident += largest(l.color) * l.intensity / 1e-8;
    for (const SpotLight& l : lights.spots) incident += largest(l.color) * l.intensity / 1e-8;
    for (const DirectionalLight& l : lights.directionals)
        incident += largest(l.color) * l.intensity;
    return std::visit(
        [&](const auto& textured) {
            // A colour texture scales its colour by at most its largest texel; a
            // metallic-roughness texture can take the roughness down to 0 (the bound's GGX
            // alpha is clamped as the lighting clamps it) and keeps metallic within [0, 1].
            auto m = textured;
            if (m.baseColorTexture) m.color *= m.baseColorTexture.texture->largestColor();
            if (m.emissiveTexture) m.emissive *= m.emissiveTexture.texture->largestColor();
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, PbrMaterial>)
                if (m.metallicRoughnessTexture) m.roughness = 0.0f;
            const double base = largest(m.color), glow = largest(m.emissive);
            if constexpr (std::is_same_v<std::decay_t<decltype(m)>, UnlitMaterial>)
                return base + glow;
            else
                return glow + base * largest(lights.ambient) + brdfBound(m) * incident;
        },
        material);
}

}  // namespace oitref
