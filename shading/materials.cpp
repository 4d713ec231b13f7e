// Light evaluation of the Lambert and Blinn-Phong models.
#include "material.h"

namespace oitref {

namespace {

// Sums brdf(toLight) * incident radiance * cos over the lights that face the surface.
template <class Brdf>
glm::vec3 accumulateLights(const LightSet& lights, const glm::vec3& p, const glm::vec3& n,
                           Brdf&& brdf) {
    glm::vec3 sum(0.0f);
    const auto add = [&](const LightSample& s) {
        const float cosTheta = glm::dot(n, s.toLight);
        if (cosTheta > 0.0f) sum += brdf(s.toLight) * s.radiance * cosTheta;
    };
    for (const PointLight& l : lights.points) add(sampleLight(l, p));
    for (const DirectionalLight& l : lights.directionals) add(sampleLight(l, p));
    return sum;
}

}  // namespace

glm::vec3 evaluateLighting(const LambertMaterial&, const Surface& s, const glm::vec3& position,
                           const LightSet& lights, const glm::vec3&) {
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const glm::vec3 lit =
        accumulateLights(lights, position, s.normal, [&](const glm::vec3&) { return diffuse; });
    return s.emissive + s.baseColor * lights.ambient + lit;
}

glm::vec3 evaluateLighting(const BlinnPhongMaterial& m, const Surface& s, const glm::vec3& position,
                           const LightSet& lights, const glm::vec3& eye) {
    const glm::vec3 v = glm::normalize(eye - position);
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const float norm = (m.shininess + 8.0f) * (kInvPi / 8.0f);
    const glm::vec3 lit = accumulateLights(lights, position, s.normal, [&](const glm::vec3& l) {
        const glm::vec3 h = glm::normalize(l + v);
        const float nh = glm::max(glm::dot(s.normal, h), 0.0f);
        return diffuse + m.specular * (norm * glm::pow(nh, m.shininess));
    });
    return s.emissive + s.baseColor * lights.ambient + lit;
}

}  // namespace oitref
