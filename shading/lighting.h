// Light evaluation of one fragment: the formulas of lighting-inl.h in float (ScalarMath), with
// glm at the edges. materials.cpp's evaluateLighting and the tests call these; the rows of
// raster/lit_rows.h run the same formulas over vectors of fragments, with the same bits.
#pragma once

#include "lights.h"
#include "material.h"

#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

namespace oitref::lighting {

// The arithmetic of lighting-inl.h for one fragment.
struct ScalarMath {
    using V = float;
    static float k(float c) { return c; }
    static bool less(float a, float b) { return a < b; }
    static float select(bool m, float a, float b) { return m ? a : b; }
    static float neg(float x) { return -x; }
    static float sqrt(float x) { return std::sqrt(x); }
    static float pow(float x, float e) { return std::pow(x, e); }
};

#include "lighting-inl.h"  // V3, sample, accumulateLights, SurfaceOf, lambert, blinnPhong, pbr

using ScalarV3 = V3<ScalarMath>;

inline ScalarV3 scalar(const glm::vec3& v) {
    return {v.x, v.y, v.z};
}
inline glm::vec3 toGlm(const ScalarV3& v) {
    return {v.x, v.y, v.z};
}
inline SurfaceOf<ScalarMath> surfaceOf(const Surface& s) {
    return {scalar(s.baseColor), scalar(s.emissive), scalar(s.normal), s.roughness, s.metallic};
}

// One light at a point: the unit direction towards it and the incident radiance (for the tests
// of the lights' falloff and of the light grid's order).
struct LightSample {
    glm::vec3 toLight{0.0f};
    glm::vec3 radiance{0.0f};
};

template <class Light> LightSample sampleLight(const Light& light, const glm::vec3& p) {
    const Sample<ScalarMath> s = sample<ScalarMath>(light, scalar(p));
    return {toGlm(s.toLight), toGlm(s.radiance)};
}

}  // namespace oitref::lighting
