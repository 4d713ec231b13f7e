// `mlab`: multi-layer alpha blending (Salvi & Vaidyanathan 2014, "Multi-layer alpha blending",
// I3D). Each pixel keeps N layers sorted by depth, each a premultiplied colour and a
// transmittance (here its alpha, 1 - transmittance) at a depth; a fragment is inserted in depth
// order, and when the layers overflow the two farthest merge into one, the nearer over the
// farther, at the nearer's depth:
//   c = c_a + t_a c_b,  t = t_a t_b.
// So the N - 1 nearest layers stay exact and the error collects at the back; it grows with
// depth complexity and falls with N (tests/reference/bounded_memory_findings_test.cpp). A pixel
// with at most N transparent surfaces in front of its nearest opaque one is exact
// (ToleranceClass::ExactWithinLayers).
//
// Memory per pixel: N x (4 B depth + 16 B RGBA) on a GPU (the paper packs RGBA8 + depth into
// 8 B a layer); here N + 1 slots of the k-buffer's 28 B (kbuffer.h: the depth key keeps the
// exact order's tie-break), plus 32 B of TileTargets. One geometry pass for the transparent
// surfaces. On a GPU the read-modify-write of a pixel's layers needs pixel synchronization
// (Intel's PixelSync, fragment-shader interlock); here a tile runs on one thread in draw order.
#pragma once

#include "kbuffer.h"

namespace oitref {

inline constexpr OptionSpec kMlabLayersOption{
    "mlab-layers",
    "Layers mlab keeps per pixel (1 ... 32); the paper's default is 4",
    OptionSpec::Kind::Integer,
    "4",
    1,
    32};
inline constexpr const OptionSpec* kMlabOptions[] = {&kMlabLayersOption};

std::unique_ptr<Strategy> makeMlab(const StrategyOptions& options);

}  // namespace oitref
