// Fixed constants of the raster pipeline, each with its reason, and the bounds that keep the
// fixed-point arithmetic exact (after Intel's Masked Occlusion Culling, which derives its
// maximum resolution from an overflow bound and asserts it).
#pragma once

#include <cstdint>
#include <limits>

namespace oitref::limits {

// 8 fractional sub-pixel bits, as docs/pipeline.md "Conventions" states and as D3D11-class GPUs do.
inline constexpr int kSubPixelBits = 8;
inline constexpr std::int64_t kSubPixelScale = std::int64_t{1} << kSubPixelBits;
inline constexpr std::int64_t kHalfPixel = kSubPixelScale / 2;  // offset of a pixel centre

// The largest framebuffer side. Larger requests are bad input, not a reason to overflow.
inline constexpr int kMaxViewport = 16384;

// The brightest radiance a scene may be able to shade (shading's radianceBound): far beyond any
// real light, and far enough below float's 3.4e38 that composites, additive blends of many
// layers and the error figures stay finite. A scene whose lights and materials could go beyond
// it is bad input.
inline constexpr double kMaxRadiance = 1e30;

// Vertices are clipped to a guard band so that every snapped window coordinate lies in
// [-kGuardBandLimit, kGuardBandLimit] pixels, whatever the viewport: the band is the viewport
// plus a margin on each side, and the margin is what is left of the limit after the largest
// viewport.
inline constexpr int kGuardBandLimit = 1 << 15;
inline constexpr int kGuardBandMargin = kGuardBandLimit - kMaxViewport;
static_assert(kGuardBandMargin > 0, "the guard band must extend beyond the largest viewport");

// Overflow bound of the edge functions. A snapped coordinate has at most
// log2(kGuardBandLimit) + kSubPixelBits + 1 bits with its sign; a coordinate difference one
// more; an edge function E = dx * py - dy * px is a sum of two products of differences.
inline constexpr int kCoordBits = 15 + kSubPixelBits + 1;  // |X| <= 2^23 sub-pixels
inline constexpr int kDeltaBits = kCoordBits + 1;          // |X1 - X0| <= 2^24
inline constexpr int kEdgeBits = 2 * kDeltaBits + 1;       // |E| <= 2^49
static_assert((std::int64_t{1} << (kCoordBits - 1)) >= std::int64_t{kGuardBandLimit}
                                                           << kSubPixelBits,
              "kCoordBits must hold the guard band in sub-pixels");
static_assert(kEdgeBits < std::numeric_limits<std::int64_t>::digits,
              "edge functions must be exact in 64-bit integers");

// Screen tiles: the unit of binning and of parallel work. 64x64 (llvmpipe's TILE_ORDER 6) was
// chosen by measurement (bench/RESULTS.md "Tile size"); the CMake option OITREF_TILE_SIZE
// exists only to repeat that measurement.
#ifndef OITREF_TILE_SIZE
#define OITREF_TILE_SIZE 64
#endif
inline constexpr int kTileSize = OITREF_TILE_SIZE;
static_assert(kTileSize >= 8 && (kTileSize & (kTileSize - 1)) == 0,
              "tiles are a power of two of at least 8 pixels");

// Lanes of the widest vector of 32-bit values the SIMD row kernels use (AVX-512): the padding
// past the end of the per-pixel arrays they load whole vectors from (raster/color_array.h).
inline constexpr int kSimdPad = 16;

// The ceiling on triangles in one frame after clipping, so that a triangle index fits 32 bits
// with room for the clipper's fan triangles.
inline constexpr std::uint64_t kMaxTriangles = std::uint64_t{1} << 31;

}  // namespace oitref::limits
