#include "framebuffer_blend.h"

#include <memory>

namespace oitref {

TileTargets& TileTargets::forThisThread(const glm::vec4& background) {
    thread_local std::unique_ptr<TileTargets> targets = std::make_unique<TileTargets>();
    targets->clear(background);
    return *targets;
}

void TileTargets::store(const TileRect& rect, Image& out) const {
    for (int y = rect.y0; y < rect.y1; ++y)
        for (int x = rect.x0; x < rect.x1; ++x) {
            const int i = (y - rect.y0) * limits::kTileSize + (x - rect.x0);
            const std::size_t o = out.index(x, y);
            out.color[o] = color[i];
            out.depth[o] = opaque[i].depth <= 1.0f ? opaque[i].depth : 1.0f;
            out.transparentCount[o] = transparentCount[i];
        }
}

}  // namespace oitref
