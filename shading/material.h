// Materials as fragment callbacks. A Material is a variant of plain parameter structs; the
// rasterizer resolves the alternative once per triangle (std::visit) and then runs a fragment
// loop specialised for it, so no fragment pays for a virtual call. shade() is the callback: the
// same pure function is called by the rasterizer and by the ground-truth ray tracer.
#pragma once

#include "alpha_program.h"
#include "fragment.h"
#include "lights.h"

#include <glm/glm.hpp>

#include <string>
#include <variant>

namespace oitref {

enum class CullMode { Back, Front, None };

// Fields every material has.
struct MaterialBase {
    std::string name;
    AlphaProgram alpha;
    CullMode cull = CullMode::Back;  // None = two-sided
    float alphaCutoff = 0.0f;        // fragments with alpha below this are discarded
};

// Colour + alpha, no lighting: for tests and analytic scenes.
struct UnlitMaterial : MaterialBase {
    glm::vec3 color{1.0f};
    glm::vec3 emissive{0.0f};
};

// Diffuse BRDF base/pi under the scene's lights and ambient term.
struct LambertMaterial : MaterialBase {
    glm::vec3 color{1.0f};
    glm::vec3 emissive{0.0f};
};

// Energy-normalised Blinn-Phong: diffuse base/pi plus specular * (n+8)/(8 pi) * cos(n,h)^n.
struct BlinnPhongMaterial : MaterialBase {
    glm::vec3 color{1.0f};
    glm::vec3 emissive{0.0f};
    glm::vec3 specular{0.04f};
    float shininess = 32.0f;
};

using Material = std::variant<UnlitMaterial, LambertMaterial, BlinnPhongMaterial>;

inline const MaterialBase& base(const Material& m) {
    return std::visit([](const auto& v) -> const MaterialBase& { return v; }, m);
}

// Whether shading reads any interpolated attribute (world position, normal, uv, view depth).
// When it does not, the rasterizer skips perspective-correct interpolation for the triangle.
inline bool readsAttributes(const UnlitMaterial& m) {
    return !m.alpha.isConstant();
}
inline bool readsAttributes(const LambertMaterial&) {
    return true;
}
inline bool readsAttributes(const BlinnPhongMaterial&) {
    return true;
}

// What a material's fragments can be, known before shading: strategies skip whole triangles in
// passes that would reject all their fragments (an opaque pass over a glass pane).
enum class Opacity { AlwaysOpaque, NeverOpaque, Varies };

inline Opacity opacityOf(const MaterialBase& m) {
    if (!m.alpha.isConstant()) return Opacity::Varies;
    return m.alpha.value >= 1.0f ? Opacity::AlwaysOpaque : Opacity::NeverOpaque;
}

inline constexpr float kInvPi = 0.31830988618379067f;

// The fragment callbacks. `eye` is the camera position in world space. Unlit is inline because
// the analytic scenes and benchmarks run it on every pixel; the lit ones live in materials.cpp.
inline ShadedFragment shade(const UnlitMaterial& m, const FragmentInput& in, const LightSet&,
                            const glm::vec3&) {
    const float a = m.alpha.evaluate(in);
    return {m.color + m.emissive, a, a < m.alphaCutoff};
}
ShadedFragment shade(const LambertMaterial& m, const FragmentInput& in, const LightSet& lights,
                     const glm::vec3& eye);
ShadedFragment shade(const BlinnPhongMaterial& m, const FragmentInput& in, const LightSet& lights,
                     const glm::vec3& eye);

inline ShadedFragment shade(const Material& m, const FragmentInput& in, const LightSet& lights,
                            const glm::vec3& eye) {
    return std::visit([&](const auto& v) { return shade(v, in, lights, eye); }, m);
}

}  // namespace oitref
