// Light evaluation of the Lambert, Blinn-Phong and physically based models for one fragment, for
// all the lights of a LightSet or the lights of a light-grid cell: lighting-inl.h's formulas in
// float.
#include "material.h"

#include "light_grid.h"
#include "lighting.h"

namespace oitref {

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

}  // namespace oitref
