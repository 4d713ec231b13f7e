// `opaque`: the z-buffer alone, every fragment treated as opaque (seed 002 §4, "None").
#pragma once

#include "strategy.h"

namespace oitref {

class OpaqueStrategy final : public Strategy {
public:
    void beginFrame(const FrameSettings& settings) override { settings_ = settings; }
    void renderTile(TileWork& work, Image& out) const override;
    std::size_t bufferBytes() const override;

private:
    FrameSettings settings_;
};

}  // namespace oitref
