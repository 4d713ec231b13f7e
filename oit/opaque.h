// `opaque`: the z-buffer alone, every fragment treated as opaque (seed 002 §4, "None").
#pragma once

#include "tile_targets.h"

namespace oitref {

class OpaqueStrategy final : public TileTargetsStrategy {
public:
    void renderTile(TileWork& work, Image& out) const override;
};

}  // namespace oitref
