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
        }
        return value;
    }
};

}  // namespace oitref
