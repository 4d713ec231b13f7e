// The values that flow between the rasterizer (or the ray tracer) and a material: what the
// material sees of a covered sample, and what it returns. Both paths fill FragmentInput the same
// way, the values a material reads with the same bits (docs/pipeline.md "Conventions"; the
// rasterizer leaves uv1 and the quads at zero where no texture reads them), so one material
// callback serves both.
#pragma once

#include "quad.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace oitref {

struct FragmentInput {
    glm::ivec2 pixel{0};       // row 0 is the top row
    float windowDepth = 0.0f;  // z_w = 0.5 * z_ndc + 0.5, in [0, 1]
    float viewDepth = 0.0f;    // distance in front of the camera along its view axis (-z_view)
    glm::vec3 worldPosition{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // interpolated world-space normal, not normalised
    glm::vec2 uv{0.0f};
    glm::vec2 uv1{0.0f};  // the second texture coordinate set (TEXCOORD_1)
    // uv and uv1 at the centres of the fragment's 2x2 quad, uvQuad.lane[quadLane(pixel)] == uv
    // and uv1Quad.lane[quadLane(pixel)] == uv1: filled only for a material whose textures read
    // that set (readsUvSet), zero otherwise.
    QuadValues<glm::vec2> uvQuad, uv1Quad;
    bool frontFacing = true;
    std::uint32_t drawIndex = 0;       // position of the draw in submission order
    std::uint32_t primitiveIndex = 0;  // triangle index inside the draw's mesh
    std::uint32_t objectId = 0;
    glm::vec3 eye{0.0f};  // the camera's position, for view-dependent opacity
};

// What a material says about the surface at a fragment (before lighting).
struct Surface {
    glm::vec3 baseColor{1.0f};
    float alpha = 1.0f;  // opacity; >= 1 means opaque (docs/pipeline.md "Conventions")
    glm::vec3 emissive{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // unit world-space shading normal, facing the viewer
    float roughness = 0.5f;
    float metallic = 0.0f;
};

// A shaded fragment: outgoing linear radiance (not premultiplied) and opacity.
struct ShadedFragment {
    glm::vec3 color{0.0f};
    float alpha = 1.0f;
    bool discarded = false;

    bool opaque() const { return alpha >= 1.0f; }
    glm::vec4 premultiplied() const {
        const float a = glm::clamp(alpha, 0.0f, 1.0f);
        return {color * a, a};
    }
};

}  // namespace oitref
