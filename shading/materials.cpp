// Light evaluation of the Lambert, Blinn-Phong and physically based models, for all the lights
// of a LightSet or the lights of a light-grid cell.
#include "material.h"

#include "light_grid.h"

#include <glm/gtc/constants.hpp>

namespace oitref {

namespace {

const glm::vec3& ambientOf(const LightSet& lights) {
    return lights.ambient;
}
const glm::vec3& ambientOf(const LightCell& cell) {
    return cell.lights->ambient;
}

// Sums brdf(toLight) * incident radiance * cos over the lights that face the surface.
template <class Lights, class Brdf>
glm::vec3 accumulateLights(const Lights& lights, const glm::vec3& p, const glm::vec3& n,
                           Brdf&& brdf) {
    glm::vec3 sum(0.0f);
    lights.forEachSample(p, [&](const LightSample& s) {
        const float cosTheta = glm::dot(n, s.toLight);
        if (cosTheta > 0.0f) sum += brdf(s.toLight, cosTheta) * s.radiance * cosTheta;
    });
    return sum;
}

}  // namespace

template <class Lights>
glm::vec3 evaluateLighting(const LambertMaterial&, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3&) {
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const glm::vec3 lit = accumulateLights(lights, position, s.normal,
                                           [&](const glm::vec3&, float) { return diffuse; });
    return s.emissive + s.baseColor * ambientOf(lights) + lit;
}

template <class Lights>
glm::vec3 evaluateLighting(const BlinnPhongMaterial& m, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3& eye) {
    const glm::vec3 v = glm::normalize(eye - position);
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const float norm = (m.shininess + 8.0f) * (kInvPi / 8.0f);
    const glm::vec3 lit =
        accumulateLights(lights, position, s.normal, [&](const glm::vec3& l, float) {
            const glm::vec3 h = glm::normalize(l + v);
            const float nh = glm::max(glm::dot(s.normal, h), 0.0f);
            return diffuse + m.specular * (norm * glm::pow(nh, m.shininess));
        });
    return s.emissive + s.baseColor * ambientOf(lights) + lit;
}

// Karis 2013: the terms that do not depend on the light (F0, alpha, k, n.v and its geometry
// factor) are computed once per fragment, as seed 000 §4.4 factors them out of the light loop.
template <class Lights>
glm::vec3 evaluateLighting(const PbrMaterial&, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3& eye) {
    const glm::vec3 v = glm::normalize(eye - position);
    const glm::vec3& n = s.normal;
    const float nv = glm::max(glm::dot(n, v), 1e-4f);
    const float alpha = glm::max(s.roughness * s.roughness, 1e-3f);
    const float a2 = alpha * alpha;
    const float k = (s.roughness + 1.0f) * (s.roughness + 1.0f) / 8.0f;
    const float gv = nv / (nv * (1.0f - k) + k);
    const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), s.baseColor, s.metallic);
    const glm::vec3 diffuse = s.baseColor * ((1.0f - s.metallic) * kInvPi);
    const glm::vec3 lit = accumulateLights(lights, position, n, [&](const glm::vec3& l, float nl) {
        const glm::vec3 h = glm::normalize(l + v);
        const float nh = glm::max(glm::dot(n, h), 0.0f);
        const float vh = glm::max(glm::dot(v, h), 0.0f);
        const float q = nh * nh * (a2 - 1.0f) + 1.0f;
        const float d = a2 / (glm::pi<float>() * q * q);
        const float g = gv * (nl / (nl * (1.0f - k) + k));
        const float c = 1.0f - vh, c2 = c * c;
        const glm::vec3 f = f0 + (1.0f - f0) * (c2 * c2 * c);
        return diffuse + f * (d * g / (4.0f * nl * nv));
    });
    return s.emissive + s.baseColor * ambientOf(lights) + lit;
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

}  // namespace oitref
