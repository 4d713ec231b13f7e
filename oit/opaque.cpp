// Opaque rendering with a z-buffer: the baseline every comparison in seed 002 §4 starts from
// ("None"). Alpha is ignored; the nearest surface (by the total depth order) wins.
#include "opaque.h"

#include "framebuffer_blend.h"

namespace oitref {

void OpaqueStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::forThisThread(settings_.background);
    OpaquePassSink<true> sink{targets};
    work.rasterize(sink);
    targets.store(work.rect, out);
}

std::size_t OpaqueStrategy::bufferBytes() const {
    return sizeof(TileTargets) * std::size_t(std::max(settings_.threads, 1));
}

}  // namespace oitref
