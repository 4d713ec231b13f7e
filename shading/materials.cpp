// Lambert and Blinn-Phong fragment callbacks.
#include "material.h"

namespace oitref {

namespace {

glm::vec3 shadingNormal(const FragmentInput& in) {
    const float len2 = glm::dot(in.normal, in.normal);
    const glm::vec3 n = len2 > 0.0f ? in.normal / glm::sqrt(len2) : glm::vec3(0.0f, 0.0f, 1.0f);
    return in.frontFacing ? n : -n;  // two-sided surfaces are lit on the side the viewer sees
}

template <class M> Surface surfaceOf(const M& m, const FragmentInput& in) {
    Surface s;
    s.baseColor = m.color;
    s.alpha = m.alpha.evaluate(in);
    s.emissive = m.emissive;
    return s;
}

template <class Brdf>
glm::vec3 accumulateLights(const LightSet& lights, const glm::vec3& p, const glm::vec3& n,
                           Brdf&& brdf) {
    glm::vec3 sum(0.0f);
    for (const PointLight& l : lights.points) {
        const LightSample s = sampleLight(l, p);
        const float cosTheta = glm::dot(n, s.toLight);
        if (cosTheta > 0.0f) sum += brdf(s.toLight) * s.radiance * cosTheta;
    }
    for (const DirectionalLight& l : lights.directionals) {
        const LightSample s = sampleLight(l, p);
        const float cosTheta = glm::dot(n, s.toLight);
        if (cosTheta > 0.0f) sum += brdf(s.toLight) * s.radiance * cosTheta;
    }
    return sum;
}

}  // namespace

ShadedFragment shade(const LambertMaterial& m, const FragmentInput& in, const LightSet& lights,
                     const glm::vec3&) {
    const Surface s = surfaceOf(m, in);
    const glm::vec3 n = shadingNormal(in);
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const glm::vec3 lit =
        accumulateLights(lights, in.worldPosition, n, [&](const glm::vec3&) { return diffuse; });
    return {s.emissive + s.baseColor * lights.ambient + lit, s.alpha, s.alpha < m.alphaCutoff};
}

ShadedFragment shade(const BlinnPhongMaterial& m, const FragmentInput& in, const LightSet& lights,
                     const glm::vec3& eye) {
    const Surface s = surfaceOf(m, in);
    const glm::vec3 n = shadingNormal(in);
    const glm::vec3 v = glm::normalize(eye - in.worldPosition);
    const glm::vec3 diffuse = s.baseColor * kInvPi;
    const float norm = (m.shininess + 8.0f) * (kInvPi / 8.0f);
    const glm::vec3 lit = accumulateLights(lights, in.worldPosition, n, [&](const glm::vec3& l) {
        const glm::vec3 h = glm::normalize(l + v);
        const float nh = glm::max(glm::dot(n, h), 0.0f);
        return diffuse + m.specular * (norm * glm::pow(nh, m.shininess));
    });
    return {s.emissive + s.baseColor * lights.ambient + lit, s.alpha, s.alpha < m.alphaCutoff};
}

}  // namespace oitref
