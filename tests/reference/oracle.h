// A brute-force oracle for the ground truth: every pixel centre against every triangle, written
// from the documented conventions (docs/pipeline.md "Conventions") and sharing no code with
// raster/ or reference/ beyond the scene types and the constants of raster/limits.h: its own
// vertex transform, clipping, snapping and fill rule, exact depths and its own composite, all in
// double or in exact integers. It is slow (pixels x triangles) and meant for small scenes.
#pragma once

#include "raster/pipeline.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace oitref::test {

struct OracleSurface {
    std::uint32_t draw = 0, primitive = 0;
    int fan = 0;       // which triangle of the primitive's clipped polygon
    double depth = 0;  // window depth at the sample, exact up to double rounding
    glm::dvec4 premultiplied{0.0};
    double brightest = 0;  // the largest colour channel before premultiplication
    bool opaque = false;
    int textures = 0;  // how many colour textures its material samples (oracle_check's slack)
};

struct OracleResult {
    int width = 0, height = 0;
    // Per pixel: every surface the fill rule gives the centre (discarded ones left out), by
    // (depth, draw, primitive, fan), those behind the first opaque one included.
    std::vector<std::vector<OracleSurface>> surfaces;
    std::vector<glm::dvec4> color;  // the front-to-back composite over the background
    // The reference's AOVs by their definitions (reference_renderer.h): transparent surfaces
    // in front of the first opaque one, its depth (1 where none), the largest channel sum of
    // the magnitudes entering the composite, the brightest colour channel composited or of the
    // background.
    std::vector<std::uint32_t> transparentCount;
    std::vector<double> opaqueDepth, magnitude, brightest;
    // The edge-ambiguous mask by its definition (docs/reference.md), pixel by pixel.
    std::vector<std::uint8_t> edgeAmbiguous;
    // Pixels where a surface's texture sample or alpha test lies within the rounding of a
    // discontinuity (a level choice, a nearest texel's edge, the cutoff, alpha 1), which the
    // float pipeline and the oracle may decide apart: left out of the comparison and counted.
    std::vector<std::uint8_t> textureAmbiguous;
};

// allOpaque: every surface opaque, alpha ignored (ReferenceOptions::allOpaque).
OracleResult renderOracle(const FrameInput& input, const glm::vec4& background,
                          bool allOpaque = false);

// The front-to-back composite of `surfaces` in the given order, over `background`.
glm::dvec4 compositeFrontToBack(const std::vector<const OracleSurface*>& surfaces,
                                const glm::dvec4& background);

}  // namespace oitref::test
