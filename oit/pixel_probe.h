// Reproducing one pixel (`oitref render --debug-pixel x,y`): every fragment the rasterizer
// generates there, in submission order, shaded, and the exact composite of them — what an exact
// strategy must produce at that pixel (after pbrt's "Debug with --debugstart x,y").
#pragma once

#include "raster/depth_order.h"
#include "raster/pipeline.h"

#include <glm/glm.hpp>

#include <vector>

namespace oitref {

struct ProbedFragment {
    DepthKey key;  // window depth, draw index, primitive index
    std::uint32_t objectId = 0;
    bool frontFacing = true;
    glm::vec3 color{0.0f};  // outgoing radiance, straight
    float alpha = 1.0f;
};

struct PixelProbe {
    std::vector<ProbedFragment> fragments;  // submission order, not counting discarded ones
    std::uint64_t discarded = 0;            // fragments the material discarded (alpha cutoff)
    DepthKey nearestOpaque = DepthKey::farthest();
    // Front-to-back over of the transparent fragments in front of the nearest opaque surface,
    // then that surface, then the background: the exact answer.
    glm::vec4 exact{0.0f};
    int transparentInFront = 0;
    // The exact composite step by step, nearest first: which fragment (index into
    // `fragments`) and the premultiplied accumulation after it; the last step is the background.
    struct Step {
        int fragment;  // -1 for the background
        glm::vec4 accumulated;
    };
    std::vector<Step> steps;
};

// Throws std::invalid_argument if (x, y) is outside the viewport.
PixelProbe probePixel(const FrameInput& input, const glm::vec4& background, int x, int y);

}  // namespace oitref
