// Binning: sorts set-up triangles into the screen tiles they may cover, keeping submission
// order inside each tile (a tile replays its triangles in the order they were drawn).
#pragma once

#include "triangle_setup.h"

#include <cstdint>
#include <span>
#include <vector>

namespace oitref {

struct TileRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels [x0, x1) x [y0, y1)
    int width() const { return x1 - x0; }
    int height() const { return y1 - y0; }
    int pixelCount() const { return width() * height(); }
};

struct TileGrid {
    int width = 0, height = 0;  // framebuffer size
    int tilesX = 0, tilesY = 0;

    static TileGrid forViewport(int width, int height);
    int tileCount() const { return tilesX * tilesY; }
    TileRect rect(int tile) const;
};

struct BinnedTriangles {
    TileGrid grid;
    // Triangles of each tile in draw order (ascending, unless binned in another order). The lists
    // keep their capacity from frame to frame.
    std::vector<std::vector<std::uint32_t>> lists;

    std::span<const std::uint32_t> tile(int t) const { return lists[std::size_t(t)]; }
};

// True when some pixel centre of `rect` may be inside the triangle: its bounding box meets the
// rect and no edge has the whole rect on its outer side.
bool triangleMayCoverRect(const SetupTriangle& tri, const TileRect& rect);

// Bins `triangles` into `out`, reusing its lists' memory. Each tile's list follows `order`
// (indices into `triangles`, raster/draw_order.h) when it is given, else ascends.
void binTriangles(std::span<const SetupTriangle> triangles, const TileGrid& grid,
                  BinnedTriangles& out, std::span<const std::uint32_t> order = {});

}  // namespace oitref
