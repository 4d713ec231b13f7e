// Opaque rendering with a z-buffer: the baseline every comparison in seed 002 §4 starts from
// ("None"). Alpha is ignored; the nearest surface (by the total depth order) wins.
#include "opaque.h"

namespace oitref {

void OpaqueStrategy::renderTile(TileWork& work, Image& out) const {
    TileTargets& targets = TileTargets::cleared(work, settings_.background);
    OpaquePassSink<true> sink{targets};
    work.rasterize(sink);
    targets.store(work.rect, out);
}

}  // namespace oitref
