// The light-culling pass of seed 000 §4.3: a screen-space grid of cells (Fig. 7a), each holding
// one bit per light that may reach a fragment in it, 32 lights to a word and as many layers of
// words as there are 32s of lights (Fig. 7b, c). Only lights that can reach the view are
// numbered. The shade-compositing pass then lights each fragment with the lights of its cell
// (LightCell) instead of all of them (§4.4).
//
// The grid is what shading reads; raster/light_grid_builder.h builds it for the pipeline's
// View, with two builders, both conservative:
//   Raster   - seed 000's: each light's proxy (a polyhedron around its sphere) is clipped at
//              the near plane and rasterized conservatively at cell resolution (Fig. 8b: every
//              cell the polygon overlaps at all), setting the light's bit with an atomic OR.
//   Analytic - the exact screen-space bounds of the sphere clipped at the near plane (Mara and
//              McGuire 2013), whose cell rectangle gets the bit.
// Depth-aware culling (seed 000 §6's future work; clustered shading, Olsson et al. 2012): with
// depthSlices > 0 each cell is cut into slices of view depth, geometric from the near to the far
// plane (evenly under an orthographic projection; one slice under any other), and a light's bit
// is set only in the slices its sphere's depth range meets; a fragment is lit by the lights of
// its own slice, found from its window depth.
//
// A light lights nothing beyond its range (lights.h), so a fragment it reaches lies in its
// sphere, in front of the near plane, and (up to the 1/256-pixel snapping of the vertices) on
// the ray through its pixel's centre: that centre lies in the projection of the clipped
// sphere, which both builders cover, and half a pixel inside its cell. Culling therefore
// leaves out only lights that contribute exactly zero, and LightCell visits the rest in
// LightSet's order: the image is the same as with all lights.
#pragma once

#include "lights.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string_view>
#include <vector>

namespace oitref {

enum class LightCulling {
    None,      // every fragment sees every light
    Raster,    // proxies rasterized conservatively (seed 000)
    Analytic,  // screen-space bounds of the clipped sphere (Mara and McGuire 2013)
};

// "none", "raster", "analytic".
std::string_view lightCullingName(LightCulling c);

struct LightGridSettings {
    LightCulling culling = LightCulling::None;
    int cellSize = 16;    // pixels per cell side
    int depthSlices = 0;  // 0: a 2D grid; else slices of view depth per cell (at most 64)
};

// The lights of one cell (of one depth slice of it), visited as LightSet::forEachLight visits
// all of them: local lights whose bit is set, in ascending order, then every directional light.
struct LightCell {
    const LightSet* lights = nullptr;
    const std::uint32_t* words = nullptr;  // `layers` words
    const std::uint32_t* local = nullptr;  // grid light -> index among points, then spots
    int layers = 0;

    // The same cell's slice `slice` (cellAt gives slice 0; slices follow one another).
    LightCell inSlice(int slice) const {
        LightCell c = *this;
        c.words += std::size_t(slice) * std::size_t(layers);
        return c;
    }

    template <class F> void forEachLight(F&& f) const {
        const std::uint32_t points = std::uint32_t(lights->points.size());
        for (int k = 0; k < layers; ++k)
            for (std::uint32_t w = words[k]; w != 0; w &= w - 1) {
                const std::uint32_t i = local[std::size_t(k) * 32 + std::countr_zero(w)];
                if (i < points)
                    f(lights->points[i]);
                else
                    f(lights->spots[i - points]);
            }
        for (const DirectionalLight& l : lights->directionals) f(l);
    }
};

class LightGrid {
public:
    // An empty grid: no cells (raster/light_grid_builder.h buildLightGrid fills it).
    int cellsX() const { return cellsX_; }
    int cellsY() const { return cellsY_; }
    int cellSize() const { return cellSize_; }
    int layers() const { return layers_; }
    // Lights numbered in the grid: the point and spot lights that can reach the view.
    std::size_t gridLights() const { return local_.size(); }

    // Depth slices per cell: 1 for a 2D grid.
    int slices() const { return slices_; }

    // Slice 0 of cell (cx, cy); LightCell::inSlice(sliceOf(depth)) gives a fragment's.
    LightCell cellAt(int cx, int cy) const {
        const std::size_t c = std::size_t(cy) * std::size_t(cellsX_) + std::size_t(cx);
        return {lights_, words_.data() + c * std::size_t(slices_) * std::size_t(layers_),
                local_.data(), layers_};
    }
    LightCell cellOfPixel(int x, int y) const { return cellAt(x / cellSize_, y / cellSize_); }
    // The slice of a fragment at window depth `depth`.
    int sliceOf(float depth) const {
        return int(std::upper_bound(sliceStarts_.begin() + 1, sliceStarts_.end(), depth) -
                   sliceStarts_.begin()) -
               1;
    }
    // Lights whose bit is set in some slice of cell (cx, cy).
    int lightsInCell(int cx, int cy) const;
    // Lights whose bit is set in slice `slice` of cell (cx, cy).
    int lightsInSlice(int cx, int cy, int slice) const;

private:
    friend class LightGridBuilder;

    const LightSet* lights_ = nullptr;
    int cellsX_ = 0, cellsY_ = 0, cellSize_ = 1, layers_ = 0;
    int slices_ = 1;
    std::vector<float> sliceStarts_;  // window depth where each slice starts
    std::vector<std::uint32_t> local_;
    // Cell-major, then slice: words_[(cell * slices + slice) * layers + light / 32].
    std::vector<std::uint32_t> words_;
};

}  // namespace oitref
