// The screen-space barycentrics and window depth along one row of a triangle, pixel by pixel
// from exact edge values: what the scalar row loop (tile_rasterizer.h's rowDepths) and the SIMD
// row kernels (oit/framebuffer_rows.h) both compute, with the same operations in the same order.
#pragma once

#include "limits.h"
#include "triangle_setup.h"

namespace oitref {

// Pixel k of the row (k = 0 at the triangle's first column in the tile) has the unbiased edge
// values e1 + k s1 and e2 + k s2. In double these are exact (|E| <= 2^kEdgeBits < 2^53), and
// converting an exact value to float rounds it once, as the int64 to float conversion does.
struct RowPlane {
    double e1 = 0, s1 = 0, e2 = 0, s2 = 0;
    float invArea = 0, z0 = 0, dz1 = 0, dz2 = 0;

    float l1(int k) const { return static_cast<float>(e1 + double(k) * s1) * invArea; }
    float l2(int k) const { return static_cast<float>(e2 + double(k) * s2) * invArea; }
    // planeDepth: clamp(z0 + l1 dz1 + l2 dz2, 0, 1).
    float depth(float l1, float l2) const { return planeDepth(z0, dz1, dz2, l1, l2); }
};
static_assert(limits::kEdgeBits < 53, "edge values must be exact in double");

// How far above the largest of its triangle's vertex depths a covered pixel's RowPlane depth can
// lie (its exact barycentrics are in [0, 1], so the exact plane lies between the vertices'
// depths): each barycentric is rounded 4 times (the edge value to float, the area to float, its
// inverse, the product), dz1 and dz2 once, the products and the two sums once each, under
// 16 * 2^-24 ~ 9.5e-7 for depths in [0, 1]; 4e-6 leaves room. Depth peeling's tile cull
// (oit/peel.cpp) relies on it.
inline constexpr float kPlaneDepthSlack = 4e-6f;

}  // namespace oitref
