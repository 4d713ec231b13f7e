// The interface every OIT strategy implements. A strategy is a tile program: for each screen
// tile it runs as many raster passes over the tile's triangles as it needs (an opaque pre-pass,
// K depth-peeling passes, one pass that builds per-pixel lists ...), then resolves the tile's
// pixels into the output image. The pipeline calls renderTile concurrently for different
// tiles, so it must only touch the given tile's pixels and its own per-tile scratch; inside a
// tile, triangles arrive in submission order.
//
// Dispatch costs one virtual call per tile; the per-fragment work is a template instantiated
// for the strategy's sink (see raster/tile_rasterizer.h).
#pragma once

#include "raster/image.h"
#include "raster/pipeline.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <string_view>

namespace oitref {

struct FrameSettings {
    int width = 0, height = 0;
    glm::vec4 background{0.0f};  // premultiplied, behind everything
    int threads = 0;             // concurrency the tiles run with (0 = synchronous)
};

class Strategy {
public:
    virtual ~Strategy() = default;

    // Called once before the frame's tiles; a strategy with frame-wide buffers allocates here.
    virtual void beginFrame(const FrameSettings& settings) = 0;

    // Renders and resolves one tile into `out`: it must write every pixel of work.rect (colour
    // and AOVs), since the image may hold the previous render.
    virtual void renderTile(TileWork& work, Image& out) const = 0;

    // Peak bytes of the strategy's own buffers during the last frame: per-tile scratch times
    // the tiles in flight, plus frame-wide buffers.
    virtual std::size_t bufferBytes() const = 0;
};

}  // namespace oitref
