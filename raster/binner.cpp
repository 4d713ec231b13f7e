// The tile grid, the edge test of a triangle against a tile, and binning in draw order (binner.h).
#include "binner.h"

#include "limits.h"

namespace oitref {

TileGrid TileGrid::forViewport(int width, int height) {
    TileGrid g;
    g.width = width;
    g.height = height;
    g.tilesX = (width + limits::kTileSize - 1) / limits::kTileSize;
    g.tilesY = (height + limits::kTileSize - 1) / limits::kTileSize;
    return g;
}

TileRect TileGrid::rect(int tile) const {
    const int tx = tile % tilesX, ty = tile / tilesX;
    TileRect r;
    r.x0 = tx * limits::kTileSize;
    r.y0 = ty * limits::kTileSize;
    r.x1 = std::min(r.x0 + limits::kTileSize, width);
    r.y1 = std::min(r.y0 + limits::kTileSize, height);
    return r;
}

bool triangleMayCoverRect(const SetupTriangle& tri, const TileRect& rect) {
    const int x0 = std::max(rect.x0, tri.minX), x1 = std::min(rect.x1 - 1, tri.maxX);
    const int y0 = std::max(rect.y0, tri.minY), y1 = std::min(rect.y1 - 1, tri.maxY);
    if (x0 > x1 || y0 > y1) return false;
    const auto centre = [](int p) {
        return std::int64_t{p} * limits::kSubPixelScale + limits::kHalfPixel;
    };
    for (int k = 0; k < 3; ++k) {
        // The pixel centre of the rect where this edge function is largest.
        const EdgeEquation& e = tri.edge[k];
        const std::int64_t px = centre(e.a > 0 ? x1 : x0);
        const std::int64_t py = centre(e.b > 0 ? y1 : y0);
        if (e.at(px, py) + tri.bias[k] < 0) return false;
    }
    return true;
}

void binTriangles(std::span<const SetupTriangle> triangles, const TileGrid& grid,
                  BinnedTriangles& out, std::span<const std::uint32_t> order) {
    const int ts = limits::kTileSize;
    out.grid = grid;
    out.lists.resize(std::size_t(grid.tileCount()));
    for (auto& list : out.lists) list.clear();
    const std::size_t count = order.empty() ? triangles.size() : order.size();
    for (std::size_t n = 0; n < count; ++n) {
        const std::uint32_t i = order.empty() ? std::uint32_t(n) : order[n];
        const SetupTriangle& t = triangles[i];
        const bool small = t.maxX / ts == t.minX / ts && t.maxY / ts == t.minY / ts;
        for (int ty = t.minY / ts; ty <= t.maxY / ts; ++ty)
            for (int tx = t.minX / ts; tx <= t.maxX / ts; ++tx) {
                const int tile = ty * grid.tilesX + tx;
                if (small || triangleMayCoverRect(t, grid.rect(tile)))
                    out.lists[std::size_t(tile)].push_back(i);
            }
    }
}

}  // namespace oitref
