// The edge-ambiguous mask: the pixels where a conforming GPU may legitimately cover different
// surfaces than oitref's rasterizer, because a boundary edge passes within one sub-pixel step of
// the pixel centre (docs/reference.md "The edge-ambiguous mask"). Computed from the set-up
// triangles alone, independently of the ground truth's candidate search.
#pragma once

#include "raster/triangle_setup.h"

#include <cstdint>
#include <span>
#include <vector>

namespace oitref {

class Executor;

// 1 for every pixel whose centre's square of +-1 sub-pixel meets a boundary edge: an edge of a
// set-up triangle that is not shared, in the opposite direction, by exactly one other set-up
// triangle of the same draw (a mesh's interior edges and a clipped polygon's fan diagonals are
// shared; silhouettes, open borders, clip edges and edges between draws are not).
std::vector<std::uint8_t> edgeAmbiguousMask(std::span<const SetupTriangle> triangles, int width,
                                            int height, const Executor& executor);

}  // namespace oitref
