// Triangle setup: divide and viewport transform in double, sub-pixel snapping, facing and culling,
// top-left edge equations and the pixel bounding box (triangle_setup.h).
#include "triangle_setup.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace oitref {

std::int64_t snapToSubPixel(double windowCoord) {
    const double limit = static_cast<double>(limits::kGuardBandLimit);
    // Clipping to the guard band keeps coordinates within the limit up to float rounding of the
    // intersection (far below a sub-pixel at the band); the clamp removes that residue.
    assert(std::abs(windowCoord) <= limit * 1.001);
    const double clamped = std::clamp(windowCoord, -limit, limit);
    return static_cast<std::int64_t>(std::nearbyint(clamped * double(limits::kSubPixelScale)));
}

namespace {

// Top-left rule for window coordinates with y pointing down and edges walked clockwise on
// screen (positive area): a top edge is horizontal and runs right (dy == 0, dx > 0); a left
// edge runs up (dy < 0). Samples exactly on other edges belong to the neighbour.
bool isTopLeft(std::int64_t dx, std::int64_t dy) {
    return dy < 0 || (dy == 0 && dx > 0);
}

EdgeEquation makeEdge(std::int64_t xa, std::int64_t ya, std::int64_t xb, std::int64_t yb) {
    // E(p) = (xb - xa)(py - ya) - (yb - ya)(px - xa): positive on the interior side.
    const std::int64_t dx = xb - xa, dy = yb - ya;
    EdgeEquation e;
    e.a = static_cast<std::int32_t>(-dy);
    e.b = static_cast<std::int32_t>(dx);
    e.c = dy * xa - dx * ya;
    return e;
}

}  // namespace

SetupOutcome setupTriangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                           int width, int height, CullMode cull, SetupTriangle& out) {
    const ClipVertex* v[3] = {&v0, &v1, &v2};
    std::array<std::int64_t, 3> x{}, y{};
    std::array<float, 3> z{}, invW{};
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4& c = v[i]->clip;
        if (!(c.w > 0.0)) return SetupOutcome::Degenerate;  // only reachable by a zero-area cut
        // The divide and viewport transform in double, in this order (docs/pipeline.md
        // "Conventions"), so that an independent implementation snaps alike.
        const double iw = 1.0 / c.w;
        const double xw = (c.x * iw * 0.5 + 0.5) * width;
        const double yw = (0.5 - c.y * iw * 0.5) * height;
        x[i] = snapToSubPixel(xw);
        y[i] = snapToSubPixel(yw);
        z[i] = static_cast<float>(std::clamp(c.z * iw * 0.5 + 0.5, 0.0, 1.0));
        invW[i] = static_cast<float>(iw);
    }
    std::int64_t area2 = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
    if (area2 == 0) return SetupOutcome::Degenerate;
    // Counter-clockwise in NDC (y up) is clockwise on screen (y down): negative area here.
    const bool front = area2 < 0;
    if ((cull == CullMode::Back && !front) || (cull == CullMode::Front && front))
        return SetupOutcome::Culled;

    std::array<int, 3> order = {0, 1, 2};
    if (area2 < 0) {
        std::swap(order[1], order[2]);
        area2 = -area2;
    }
    out.area2 = area2;
    out.frontFacing = front;
    std::array<std::int64_t, 3> sx{}, sy{};  // snapped coordinates in edge order
    for (int k = 0; k < 3; ++k) {
        const int i = order[k];
        sx[k] = x[i];
        sy[k] = y[i];
        out.x[k] = static_cast<std::int32_t>(x[i]);
        out.y[k] = static_cast<std::int32_t>(y[i]);
        out.windowDepth[k] = z[i];
        out.invW[k] = invW[i];
        out.world[k] = v[i]->world;
        out.normal[k] = v[i]->normal;
        out.uv[k] = v[i]->uv;
        out.uv1[k] = v[i]->uv1;
        out.viewDepth[k] = v[i]->viewDepth;
    }
    for (int k = 0; k < 3; ++k) {
        const int a = (k + 1) % 3, b = (k + 2) % 3;
        out.edge[k] = makeEdge(sx[a], sy[a], sx[b], sy[b]);
        out.bias[k] = isTopLeft(sx[b] - sx[a], sy[b] - sy[a]) ? 0 : -1;
    }

    const auto [minXs, maxXs] = std::minmax({sx[0], sx[1], sx[2]});
    const auto [minYs, maxYs] = std::minmax({sy[0], sy[1], sy[2]});
    out.minX = int(std::max<std::int64_t>(firstPixelAtOrAfter(minXs), 0));
    out.maxX = int(std::min<std::int64_t>(lastPixelAtOrBefore(maxXs), width - 1));
    out.minY = int(std::max<std::int64_t>(firstPixelAtOrAfter(minYs), 0));
    out.maxY = int(std::min<std::int64_t>(lastPixelAtOrBefore(maxYs), height - 1));
    if (out.minX > out.maxX || out.minY > out.maxY) return SetupOutcome::OutsideViewport;
    return SetupOutcome::Emitted;
}

}  // namespace oitref
