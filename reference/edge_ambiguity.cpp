// The edge-ambiguous mask (edge_ambiguity.h): the boundary edges found by sorting every edge of
// the frame, then each one's band of pixels marked row by row in exact integer arithmetic.
#include "edge_ambiguity.h"

#include "raster/executor.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace oitref {

namespace {

// An edge with its end points in a canonical order, and whether the triangle runs it that way.
struct Edge {
    std::uint32_t draw;
    std::int32_t ax, ay, bx, by;
    bool forward;

    auto endpoints() const { return std::tie(draw, ax, ay, bx, by); }
};

std::int64_t floorDiv(std::int64_t n, std::int64_t d) {
    if (d < 0) n = -n, d = -d;
    return n >= 0 ? n / d : -((-n + d - 1) / d);
}
std::int64_t ceilDiv(std::int64_t n, std::int64_t d) {
    return -floorDiv(-n, d);
}

// Whether the band of forEachBandPixel (below) may hold a pixel centre, in a few integer
// operations per row. In a row whose strip the edge crosses, its points lie within |dx / dy|
// of x(cy) on the edge's line, so a centre in the band lies within w = 1 + |dx / dy| of x(cy):
// with P = (x(cy) - half) dy, some multiple of M = 256 dy lies within (1 + |dx / dy|) dy of P.
// P grows by 256 dx from row to row, so P mod M is carried along without a division. Rows
// and columns outside the viewport are not excluded: the answer may be yes for a band that
// holds no centre, never no for one that does.
bool bandMayHoldCentre(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1,
                       int height) {
    const std::int64_t s = limits::kSubPixelScale, half = limits::kHalfPixel;
    // From the upper end down: dy >= 0.
    const bool down = y0 <= y1;
    const std::int64_t ax = down ? x0 : x1, ay = down ? y0 : y1;
    const std::int64_t dx = down ? x1 - x0 : x0 - x1, dy = down ? y1 - y0 : y0 - y1;
    const std::int64_t rowFirst = std::max<std::int64_t>(0, firstPixelAtOrAfter(ay - 1));
    const std::int64_t rowLast =
        std::min<std::int64_t>(height - 1, lastPixelAtOrBefore(ay + dy + 1));
    if (rowFirst > rowLast) return false;
    if (dy == 0) return true;  // horizontal, passing a row's strip: decided by forEachBandPixel
    const std::int64_t m = s * dy, reach = dy + std::abs(dx);
    if (2 * reach >= m) return true;  // the band is at least a pixel wide in every row
    // P mod M by a quotient in double (P < 2^51 is exact there; the quotient may be one off,
    // which the corrections mend): a division by a variable in 64-bit integers is several
    // times slower, and this runs for every edge of the frame.
    const auto mod = [m](std::int64_t p) {
        std::int64_t q = p - m * std::int64_t(std::floor(double(p) / double(m)));
        if (q < 0) q += m;
        if (q >= m) q -= m;
        return q;
    };
    const std::int64_t step = mod(s * dx);
    std::int64_t q = mod((ax - half) * dy + (rowFirst * s + half - ay) * dx);
    for (std::int64_t row = rowFirst; row <= rowLast; ++row) {
        if (q <= reach || m - q <= reach) return true;
        q += step;
        if (q >= m) q -= m;
    }
    return false;
}

// Calls visit(column, row) for the pixels whose centre c has |c - p| <= 1 sub-pixel on both
// axes for some point p of the edge, row by row: the edge's x extent over the row's strip
// [cy - 1, cy + 1], in exact integer arithmetic. A row is first tried in double, whose error
// (below 1e-8 sub-pixels) the 1e-6 margin covers: only rows that may hold such a centre pay
// for the exact divisions. Stops when visit returns false; returns false then.
template <class Visit> bool forEachBandPixel(const Edge& e, int width, int height, Visit visit) {
    const std::int64_t s = limits::kSubPixelScale, half = limits::kHalfPixel;
    const std::int64_t ylo = std::min(e.ay, e.by), yhi = std::max(e.ay, e.by);
    const std::int64_t dx = std::int64_t{e.bx} - e.ax, dy = std::int64_t{e.by} - e.ay;
    const double slope = dy == 0 ? 0.0 : double(dx) / double(dy);
    const std::int64_t rowFirst = std::max<std::int64_t>(0, firstPixelAtOrAfter(ylo - 1));
    const std::int64_t rowLast = std::min<std::int64_t>(height - 1, lastPixelAtOrBefore(yhi + 1));
    for (std::int64_t row = rowFirst; row <= rowLast; ++row) {
        const std::int64_t cy = row * s + half;
        const std::int64_t y0 = std::max(ylo, cy - 1), y1 = std::min(yhi, cy + 1);
        std::int64_t lo, hi;  // ceil of the least x of the edge in the strip, floor of the largest
        if (dy == 0) {
            lo = std::min(e.ax, e.bx);
            hi = std::max(e.ax, e.bx);
        } else {
            const double x0 = double(e.ax) + double(y0 - e.ay) * slope,
                         x1 = double(e.ax) + double(y1 - e.ay) * slope;
            const double loBound = std::ceil(std::min(x0, x1) - 1e-6),
                         hiBound = std::floor(std::max(x0, x1) + 1e-6);
            const double firstX = std::ceil((loBound - 1.0 - double(half)) / double(s)),
                         lastX = std::floor((hiBound + 1.0 - double(half)) / double(s));
            if (firstX > lastX || lastX < 0.0 || firstX > double(width - 1)) continue;
            // x(y) = ax + (y - ay) dx / dy, linear: its extreme values are at y0 and y1.
            const std::int64_t n0 = (y0 - e.ay) * dx, n1 = (y1 - e.ay) * dx;
            lo = e.ax + std::min(ceilDiv(n0, dy), ceilDiv(n1, dy));
            hi = e.ax + std::max(floorDiv(n0, dy), floorDiv(n1, dy));
        }
        const std::int64_t colFirst = std::max<std::int64_t>(0, firstPixelAtOrAfter(lo - 1));
        const std::int64_t colLast = std::min<std::int64_t>(width - 1, lastPixelAtOrBefore(hi + 1));
        for (std::int64_t col = colFirst; col <= colLast; ++col)
            if (!visit(col, row)) return false;
    }
    return true;
}

}  // namespace

std::vector<std::uint8_t> edgeAmbiguousMask(std::span<const SetupTriangle> triangles, int width,
                                            int height, const Executor& executor) {
    // Most edges pass no pixel centre within a sub-pixel step: only those that may take part in
    // the search for shared edges (an edge and its twin are the same segment: both or neither).
    constexpr std::size_t kChunk = 4096;
    std::vector<std::vector<Edge>> chunks((triangles.size() + kChunk - 1) / kChunk);
    executor.parallelForChunks(triangles.size(), kChunk, [&](std::size_t begin, std::size_t end) {
        std::vector<Edge>& found = chunks[begin / kChunk];
        for (std::size_t i = begin; i < end; ++i) {
            const SetupTriangle& t = triangles[i];
            for (int k = 0; k < 3; ++k) {
                // Edge k runs from vertex k + 1 to vertex k + 2 (triangle_setup.cpp).
                const std::size_t a = std::size_t((k + 1) % 3), b = std::size_t((k + 2) % 3);
                const std::int32_t ax = t.x[a], ay = t.y[a], bx = t.x[b], by = t.y[b];
                if (!bandMayHoldCentre(ax, ay, bx, by, height)) continue;
                const bool forward = ax < bx || (ax == bx && ay < by);
                found.push_back(forward ? Edge{t.drawIndex, ax, ay, bx, by, true}
                                        : Edge{t.drawIndex, bx, by, ax, ay, false});
            }
        }
    });
    std::size_t total = 0;
    for (const std::vector<Edge>& c : chunks) total += c.size();
    std::vector<Edge> edges;
    edges.reserve(total);
    for (const std::vector<Edge>& c : chunks) edges.insert(edges.end(), c.begin(), c.end());
    std::sort(edges.begin(), edges.end(), [](const Edge& l, const Edge& r) {
        return std::tie(l.draw, l.ax, l.ay, l.bx, l.by, l.forward) <
               std::tie(r.draw, r.ax, r.ay, r.bx, r.by, r.forward);
    });
    std::vector<std::uint8_t> mask(std::size_t(width) * std::size_t(height), 0);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t end = i + 1;
        while (end < edges.size() && edges[end].endpoints() == edges[i].endpoints()) ++end;
        const bool interior = end - i == 2 && edges[i].forward != edges[i + 1].forward;
        if (!interior)
            for (std::size_t k = i; k < end; ++k)
                forEachBandPixel(edges[k], width, height, [&](std::int64_t col, std::int64_t row) {
                    mask[std::size_t(row) * std::size_t(width) + std::size_t(col)] = 1;
                    return true;
                });
        i = end;
    }
    return mask;
}

}  // namespace oitref
