// Programmable per-fragment opacity (seed 000 §1, Fig. 4: "the opacity remains programmable at
// fragment level", with a see-through lens and a depth fade-out as examples). An AlphaProgram is
// data; evaluate() is the function both the rasterizer and the reference call.
#pragma once

#include "fragment.h"

#include <glm/glm.hpp>

namespace oitref {

struct AlphaProgram {
    enum class Kind {
        Constant,       // alpha = value
        ViewDepthFade,  // alpha goes from nearAlpha at nearDepth to farAlpha at farDepth
        ScreenLens,     // alpha = lensAlpha inside a screen-space circle, value outside
        // Seed 000 Fig. 4's pbr_lens_fade_out: value, faded out inside a see-through lens
        // (times clamp(distance to lensCenter / lensRadius, 0, 1)) and close to the camera
        // (times smoothstep(0, 1, viewDepth / fadeDistance)); a zero radius or distance leaves
        // its factor out.
        LensDepthFade,
        // View-dependent (seed 000 §3.2: "based on the Fresnel factor"): Schlick's Fresnel
        // with value as the alpha at normal incidence, value + (1 - value) (1 - |n.v|)^5, so
        // that a pane turns opaque at grazing angles.
        Fresnel,
        // value inside a world-space box, outsideAlpha elsewhere: some parts of an object
        // transparent and the rest opaque (seed 000 Fig. 1b), decided per fragment.
        WorldBox,
    };
    Kind kind = Kind::Constant;
    float value = 1.0f;
    // ViewDepthFade
    float nearDepth = 0.0f, farDepth = 1.0f;
    float nearAlpha = 1.0f, farAlpha = 0.0f;
    // ScreenLens: centre and radius in pixels; a soft edge of lensFeather pixels
    glm::vec2 lensCenter{0.0f};
    float lensRadius = 0.0f;
    float lensFeather = 0.0f;
    float lensAlpha = 0.0f;
    // LensDepthFade (with lensCenter and lensRadius)
    float fadeDistance = 0.0f;
    // WorldBox
    glm::vec3 boxMin{0.0f}, boxMax{0.0f};
    float outsideAlpha = 1.0f;

    // True when the value depends on nothing but the material, so the rasterizer may skip
    // interpolating attributes the material does not read.
    bool isConstant() const { return kind == Kind::Constant; }

    float evaluate(const FragmentInput& in) const {
        switch (kind) {
        case Kind::Constant: return value;
        case Kind::ViewDepthFade: {
            const float span = farDepth - nearDepth;
            const float t = span != 0.0f ? glm::clamp((in.viewDepth - nearDepth) / span, 0.0f, 1.0f)
                                         : (in.viewDepth < nearDepth ? 0.0f : 1.0f);
            return glm::mix(nearAlpha, farAlpha, t);
        }
        case Kind::ScreenLens: {
            const glm::vec2 centre = glm::vec2(in.pixel) + 0.5f;
            const float d = glm::distance(centre, lensCenter);
            if (lensFeather <= 0.0f) return d < lensRadius ? lensAlpha : value;
            const float t = glm::clamp((d - lensRadius) / lensFeather, 0.0f, 1.0f);
            return glm::mix(lensAlpha, value, t);
        }
        case Kind::LensDepthFade: {
            float a = value;
            if (lensRadius > 0.0f)
                a *= glm::clamp(glm::distance(glm::vec2(in.pixel) + 0.5f, lensCenter) / lensRadius,
                                0.0f, 1.0f);
            if (fadeDistance > 0.0f) {
                const float t = glm::clamp(in.viewDepth / fadeDistance, 0.0f, 1.0f);
                a *= t * t * (3.0f - 2.0f * t);
            }
            return a;
        }
        case Kind::WorldBox: {
            const glm::vec3& p = in.worldPosition;
            const bool inside = glm::all(glm::greaterThanEqual(p, boxMin)) &&
                                glm::all(glm::lessThanEqual(p, boxMax));
            return inside ? value : outsideAlpha;
        }
        case Kind::Fresnel: {
            const float len2 = glm::dot(in.normal, in.normal);
            const glm::vec3 toEye = in.eye - in.worldPosition;
            const float eye2 = glm::dot(toEye, toEye);
            if (!(len2 > 0.0f && eye2 > 0.0f)) return value;
            const float c =
                glm::min(glm::abs(glm::dot(in.normal, toEye)) / glm::sqrt(len2 * eye2), 1.0f);
            const float m = 1.0f - c, m2 = m * m;
            return value + (1.0f - value) * (m2 * m2 * m);
        }
        }
        return value;
    }
};

}  // namespace oitref
