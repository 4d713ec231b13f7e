// The light grid's lookups: the name of each culling mode and the count of a cell's lights
// (light_grid.h). raster/light_grid_builder.cpp builds it.
#include "light_grid.h"

#include <bit>

namespace oitref {

std::string_view lightCullingName(LightCulling c) {
    switch (c) {
    case LightCulling::None: return "none";
    case LightCulling::Raster: return "raster";
    case LightCulling::Analytic: return "analytic";
    }
    return "none";
}

int LightGrid::lightsInCell(int cx, int cy) const {
    const LightCell c = cellAt(cx, cy);
    int n = 0;
    for (int k = 0; k < layers_; ++k) {
        std::uint32_t any = 0;
        for (int slice = 0; slice < slices_; ++slice) any |= c.inSlice(slice).words[k];
        n += std::popcount(any);
    }
    return n;
}

int LightGrid::lightsInSlice(int cx, int cy, int slice) const {
    const LightCell c = cellAt(cx, cy).inSlice(slice);
    int n = 0;
    for (int k = 0; k < layers_; ++k) n += std::popcount(c.words[k]);
    return n;
}

}  // namespace oitref
