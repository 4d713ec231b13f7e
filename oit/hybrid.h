// `hybrid`: hybrid transparency (Maule, Comba, Torchelsen & Bastos 2013, "Hybrid
// Transparency", I3D). The K nearest transparent fragments of a pixel are kept sorted and
// composited exactly (the k-buffer's core, kbuffer.h); every fragment behind them is
// accumulated unsorted, its premultiplied colour summed and counted, and resolved as a weighted
// average (compositing::weightedAverage, Bavoil & Myers) behind the core. The core is exact,
// so a pixel with at most K transparent surfaces in front of its nearest opaque one is exact
// (ToleranceClass::ExactWithinLayers), and beyond K only the far tail is approximate, where
// weighted blending would approximate everything.
//
// Memory per pixel: K x (depth key 12 B + RGBA 16 B) for the core (K + 1 slots here), 16 B
// tail sum and 4 B count, plus 32 B of TileTargets. One geometry pass for the transparent
// surfaces. On a GPU the core needs fragment-shader interlock or a spin lock (Maule et al.
// used a per-pixel lock); the tail is additive blending.
#pragma once

#include "kbuffer.h"

namespace oitref {

inline constexpr OptionSpec kHybridKOption{
    "hybrid-k",
    "Fragments hybrid keeps sorted per pixel, the K nearest (1 ... 32)",
    OptionSpec::Kind::Integer,
    "4",
    1,
    32};
inline constexpr const OptionSpec* kHybridOptions[] = {&kHybridKOption};

std::unique_ptr<Strategy> makeHybrid(const StrategyOptions& options);

}  // namespace oitref
