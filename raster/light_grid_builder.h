// Building the light grid (shading/light_grid.h) for the pipeline's View: the local lights
// outside the frustum are left out, the view depth is sliced, and each light is binned into the
// cells its proxy covers when rasterized conservatively at cell resolution (seed 000 §4.3,
// Fig. 8b) or its sphere's analytic screen bounds (Mara & McGuire 2013). It is a rasterizer of
// light volumes, so it lives beside the raster pipeline; the grid is what shading reads.
#pragma once

#include "mesh.h"

#include "shading/light_grid.h"
#include "shading/lights.h"

#include <cstddef>
#include <functional>

namespace oitref {

// Calls body(i) for i in [0, count), possibly concurrently (the pipeline's Executor).
using ParallelFor =
    std::function<void(std::size_t count, const std::function<void(std::size_t)>& body)>;

// Culls and bins `lights` (kept by pointer: they must outlive the grid's use) into `grid` for
// `view`, one light per parallelFor item (one after another when it is empty). The bits are
// set with atomic ORs, so the grid is the same whatever the order. Throws
// std::invalid_argument for cells outside 1-1024 pixels or more than 64 depth slices.
void buildLightGrid(LightGrid& grid, const LightSet& lights, const View& view,
                    const LightGridSettings& settings, const ParallelFor& parallelFor = {});

}  // namespace oitref
