// Punctual lights. Point and spot lights have a radius (`range`) at which their light ends:
// intensity falls off with inverse square distance, windowed by Karis 2013's smooth window
// (1 - (d/r)^4)^2, which is exactly zero from d = r on. A light grid (light_grid.h) that culls
// by that radius therefore changes no pixel. Range 0 means unbounded (never culled).
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace oitref {

struct PointLight {
    glm::vec3 position{0.0f};
    glm::vec3 color{1.0f};
    float intensity = 1.0f;  // radiant intensity scale: radiance at distance d is I / d^2
    float range = 0.0f;      // radius of influence; 0: unbounded
};

// A point light restricted to a cone (Karis 2013): full intensity inside the inner angle,
// falling to zero at the outer angle as ((cos - cos outer) / (cos inner - cos outer))^2.
struct SpotLight {
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit axis of the cone, away from the light
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;
    float cosInner = 1.0f;  // cosines of the cone's half angles, cosInner > cosOuter
    float cosOuter = 0.0f;
};

struct DirectionalLight {
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // direction the light travels
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
};

struct LightSet {
    std::vector<PointLight> points;
    std::vector<SpotLight> spots;
    std::vector<DirectionalLight> directionals;
    glm::vec3 ambient{0.0f};

    // Point and spot lights, numbered points first: what a light grid culls.
    std::size_t localCount() const { return points.size() + spots.size(); }

    // Calls f(light) for every light, in the order points, spots, directionals. Shading sums
    // in this order (shading/lighting-inl.h), so a light grid that visits a subset in the same
    // order gives the same sum whenever the lights left out contribute exactly zero.
    template <class F> void forEachLight(F&& f) const {
        for (const PointLight& l : points) f(l);
        for (const SpotLight& l : spots) f(l);
        for (const DirectionalLight& l : directionals) f(l);
    }
};

}  // namespace oitref
