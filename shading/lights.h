// Punctual lights. Point lights have a finite range (DESIGN.md "lights with finite range") so
// that the later light grid can bound them; intensity falls off with inverse square distance,
// windowed to reach zero at the range (Karis 2013's smooth window).
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace oitref {

struct PointLight {
    glm::vec3 position{0.0f};
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // radiant intensity scale: radiance at distance d is I / d^2
    float range = 0.0f;      // 0: unbounded
};

struct DirectionalLight {
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // direction the light travels
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
};

struct LightSet {
    std::vector<PointLight> points;
    std::vector<DirectionalLight> directionals;
    glm::vec3 ambient{0.0f};
};

// Incident irradiance scale and direction towards the light, for one light at a point.
struct LightSample {
    glm::vec3 toLight{0.0f};  // unit
    glm::vec3 radiance{0.0f};
};

inline LightSample sampleLight(const PointLight& light, const glm::vec3& p) {
    const glm::vec3 d = light.position - p;
    const float dist2 = glm::max(glm::dot(d, d), 1e-8f);
    float window = 1.0f;
    if (light.range > 0.0f) {
        const float r = dist2 / (light.range * light.range);
        const float w = glm::clamp(1.0f - r * r, 0.0f, 1.0f);
        window = w * w;
    }
    return {d * (1.0f / glm::sqrt(dist2)), light.color * (light.intensity * window / dist2)};
}

inline LightSample sampleLight(const DirectionalLight& light, const glm::vec3&) {
    return {-glm::normalize(light.direction), light.color * light.intensity};
}

}  // namespace oitref
