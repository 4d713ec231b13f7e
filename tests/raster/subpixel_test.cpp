// Sub-pixel precision: vertices snap to 1/256 px, and a move of one sub-pixel step changes
// coverage exactly as an independent oracle predicts. The oracle does not share code with the
// rasterizer: it treats a pixel centre as covered when the centre nudged by (e, e^2), for an
// infinitesimal e, lies strictly inside the triangle. That nudge is the top-left rule for
// window coordinates with y down (left and top edges own their samples).
#include "tests/support/raster_harness.h"

#include <gtest/gtest.h>

#include <random>

namespace oitref::test {
namespace {

using I64 = std::int64_t;

struct SubTri {
    I64 x[3], y[3];  // sub-pixels
};

int sign(I64 v) {
    return (v > 0) - (v < 0);
}

bool oracleCovers(const SubTri& t, I64 px, I64 py) {
    const I64 area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.y[1] - t.y[0]) * (t.x[2] - t.x[0]);
    if (area == 0) return false;
    const int orient = area > 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i) {
        const int a = i, b = (i + 1) % 3;
        const I64 dx = t.x[b] - t.x[a], dy = t.y[b] - t.y[a];
        // Cross product of the edge with (p + (e, e^2) - a), by powers of e.
        const I64 c0 = dx * (py - t.y[a]) - dy * (px - t.x[a]);
        const I64 c1 = -dy;  // coefficient of e
        const I64 c2 = dx;   // coefficient of e^2
        const int s = c0 != 0 ? sign(c0) : c1 != 0 ? sign(c1) : sign(c2);
        if (s * orient <= 0) return false;
    }
    return true;
}

SimpleFrame frameOf(const View& view, const SubTri& t) {
    std::vector<glm::vec3> p;
    for (int i = 0; i < 3; ++i)
        p.push_back(ndcFromWindow(view, double(t.x[i]) / 256.0, double(t.y[i]) / 256.0));
    return simpleFrame(view, p, {0, 1, 2});
}

int countMismatches(const View& view, const SubTri& t) {
    const CoverageResult r = rasterizeCoverage(frameOf(view, t).input());
    int mismatches = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            const bool expected = oracleCovers(t, x * 256 + 128, y * 256 + 128);
            if (expected != (r.at(x, y) == 1)) ++mismatches;
        }
    return mismatches;
}

TEST(SubPixel, CoverageMatchesOracleUnderOneStepMoves) {
    const View view = identityView(32, 32);
    std::mt19937 rng(42);
    // Coordinates on a coarse grid of pixel centres and edges, so that many edges pass exactly
    // through sample points; then moved by -1, 0, +1 sub-pixel steps.
    std::uniform_int_distribution<int> coarse(0, 64);
    for (int trial = 0; trial < 60; ++trial) {
        SubTri t;
        for (int i = 0; i < 3; ++i) {
            t.x[i] = coarse(rng) * 128;
            t.y[i] = coarse(rng) * 128;
        }
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
                SubTri m = t;
                for (int i = 0; i < 3; ++i) m.x[i] += dx, m.y[i] += dy;
                ASSERT_EQ(countMismatches(view, m), 0)
                    << "trial " << trial << " moved by (" << dx << ", " << dy << ")/256 px";
            }
    }
}

TEST(SubPixel, EdgeThroughPixelCentresFollowsTopLeftRule) {
    const View view = identityView(32, 32);
    // A rectangle [10.5, 20.5] x [5.5, 15.5] as two triangles: its left column (centre 10.5)
    // and top row (5.5) are covered, its right column (20.5) and bottom row (15.5) are not.
    const auto rect = [&](double x0, double y0, double x1, double y1) {
        return simpleFrame(view,
                           {ndcFromWindow(view, x0, y0), ndcFromWindow(view, x1, y0),
                            ndcFromWindow(view, x1, y1), ndcFromWindow(view, x0, y1)},
                           {0, 1, 2, 0, 2, 3});
    };
    const CoverageResult r = rasterizeCoverage(rect(10.5, 5.5, 20.5, 15.5).input());
    EXPECT_EQ(r.at(10, 8), 1) << "left edge owns its centres";
    EXPECT_EQ(r.at(20, 8), 0) << "right edge does not";
    EXPECT_EQ(r.at(14, 5), 1) << "top edge owns its centres";
    EXPECT_EQ(r.at(14, 15), 0) << "bottom edge does not";
    EXPECT_EQ(r.raster.generated, 10u * 10u);

    // One sub-pixel step to the right removes the left column and adds the right one.
    const double step = 1.0 / 256.0;
    const CoverageResult moved =
        rasterizeCoverage(rect(10.5 + step, 5.5, 20.5 + step, 15.5).input());
    EXPECT_EQ(moved.at(10, 8), 0);
    EXPECT_EQ(moved.at(20, 8), 1);
    EXPECT_EQ(moved.raster.generated, 10u * 10u);

    // A quarter step rounds back onto the same sub-pixel: no change.
    const CoverageResult half = rasterizeCoverage(rect(10.5 + step / 4, 5.5, 20.5, 15.5).input());
    EXPECT_EQ(half.count, r.count);
}

}  // namespace
}  // namespace oitref::test
