// Homogeneous clipping of one triangle. The near and far planes are clipped exactly, so a
// triangle that passes through the camera plane renders exactly its visible part and no vertex
// behind the camera reaches the perspective divide. x and y are clipped only against a guard
// band (limits.h) far outside the viewport: that bounds the fixed-point window coordinates and
// leaves the viewport edges to the rasterizer, as GPUs do.
#pragma once

#include "vertex_stage.h"

#include <array>

namespace oitref {

// A convex polygon of at most 3 + 6 vertices (one more per clip plane), with room to spare:
// rounding can make a clipped polygon very slightly non-convex, and a plane could then cut it
// more than twice. clipTriangle drops a polygon that would overflow (it is a sliver).
struct ClippedPolygon {
    static constexpr int kCapacity = 12;
    std::array<ClipVertex, kCapacity> vertices;
    int count = 0;
};

// The guard band in NDC units for a viewport of `width` x `height` pixels (see limits.h).
struct GuardBand {
    double x = 1.0, y = 1.0;
    static GuardBand forViewport(int width, int height);
};

// Clips triangle (a, b, c) against near, far, then the guard band's left, right, bottom and top
// (Sutherland-Hodgman, in double: for each edge (cur, next) of the polygon so far, cur if it is
// inside, then the crossing point if the edge crosses). The result keeps the winding of the
// input; count < 3 means nothing is left. A crossing point is computed from the inside vertex
// towards the outside one, p_in + t (p_out - p_in) with t = d_in / (d_in - d_out), so two
// triangles sharing an edge get bit-identical new vertices (no cracks).
ClippedPolygon clipTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                            const GuardBand& band);

// True when the triangle lies inside every plane and needs no clipping (the common case).
bool insideAllPlanes(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                     const GuardBand& band);

}  // namespace oitref
