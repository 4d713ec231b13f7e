// The tile's colour, opaque depth and transparent-fragment buffers copied out to the image
// (tile_targets.h; seed 002 §2.3-2.4: the GPU framebuffer, with its depth buffer, for one tile).
#include "tile_targets.h"

#include <algorithm>

namespace oitref {

void TileTargets::store(const TileRect& rect, Image& out) const {
    const int w = rect.width();
    for (int y = rect.y0; y < rect.y1; ++y) {
        const int row = (y - rect.y0) * limits::kTileSize;
        const std::size_t o = out.index(rect.x0, y);
        for (int x = 0; x < w; ++x) out.color[o + x] = color.get(std::size_t(row + x));
        std::copy_n(&transparentCount[row], w, &out.transparentCount[o]);
        for (int x = 0; x < w; ++x)  // infinity (nothing opaque) reads as the far plane
            out.depth[o + x] = std::min(opaque[row + x].depth, 1.0f);
    }
}

}  // namespace oitref
