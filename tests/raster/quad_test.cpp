// The 2x2 quads of fragment shading (shading/quad.h, raster/triangle_setup.h quadUv): dFdx and
// dFdy as GLSL 4.60 §8.14.1 defines them, coarse and fine; a covered lane's uv with the bits of
// the fragment the rasterizer's row loop gives the same pixel; helper lanes extrapolating the
// triangle's perspective-correct plane, against a closed form in double that shares no code.
#include "raster/row_plane.h"
#include "raster/triangle_setup.h"
#include "shading/quad.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <iostream>
#include <random>

namespace oitref {
namespace {

// Lanes TL, TR, BL, BR hold 1, 3, 7, 15: every difference is its own number.
TEST(Quad, DerivativesAreTheDifferencesGlslDefines) {
    const QuadValues<float> q{{1.0f, 3.0f, 7.0f, 15.0f}};
    // Fine: the difference inside the lane's own row (x) or column (y).
    EXPECT_EQ(q.dFdx(kTopLeft, DerivativePrecision::Fine), 2.0f);
    EXPECT_EQ(q.dFdx(kTopRight, DerivativePrecision::Fine), 2.0f);
    EXPECT_EQ(q.dFdx(kBottomLeft, DerivativePrecision::Fine), 8.0f);
    EXPECT_EQ(q.dFdx(kBottomRight, DerivativePrecision::Fine), 8.0f);
    EXPECT_EQ(q.dFdy(kTopLeft, DerivativePrecision::Fine), 6.0f);
    EXPECT_EQ(q.dFdy(kBottomLeft, DerivativePrecision::Fine), 6.0f);
    EXPECT_EQ(q.dFdy(kTopRight, DerivativePrecision::Fine), 12.0f);
    EXPECT_EQ(q.dFdy(kBottomRight, DerivativePrecision::Fine), 12.0f);
    // Coarse: the top row and the left column for the whole quad.
    for (const int lane : {kTopLeft, kTopRight, kBottomLeft, kBottomRight}) {
        EXPECT_EQ(q.dFdx(lane, DerivativePrecision::Coarse), 2.0f) << lane;
        EXPECT_EQ(q.dFdy(lane, DerivativePrecision::Coarse), 6.0f) << lane;
    }
    EXPECT_EQ(quadLane({4, 6}), kTopLeft);
    EXPECT_EQ(quadLane({5, 6}), kTopRight);
    EXPECT_EQ(quadLane({4, 7}), kBottomLeft);
    EXPECT_EQ(quadLane({5, 7}), kBottomRight);
}

// uv at a pixel centre in double from the snapped window positions and the vertices' 1/w: the
// screen-space barycentrics by signed areas, then perspective correction.
glm::dvec2 closedFormUv(const SetupTriangle& t, int x, int y) {
    const double px = x * 256.0 + 128.0, py = y * 256.0 + 128.0;
    const auto area = [](double ax, double ay, double bx, double by, double cx, double cy) {
        return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    };
    const double whole = area(t.x[0], t.y[0], t.x[1], t.y[1], t.x[2], t.y[2]);
    const double b[3] = {area(px, py, t.x[1], t.y[1], t.x[2], t.y[2]) / whole,
                         area(t.x[0], t.y[0], px, py, t.x[2], t.y[2]) / whole,
                         area(t.x[0], t.y[0], t.x[1], t.y[1], px, py) / whole};
    double sum = 0;
    glm::dvec2 uv(0.0);
    for (int k = 0; k < 3; ++k) {
        const double w = b[k] * double(t.invW[std::size_t(k)]);
        sum += w;
        uv += w * glm::dvec2(t.uv[std::size_t(k)]);
    }
    return uv / sum;
}

bool sameBits(glm::vec2 a, glm::vec2 b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Random triangles under perspective (w from 0.2 to 20 per vertex, uv up to +-8), set up as the
// pipeline does; every pixel of each one's bounding box, covered (its own lane) or not (a helper).
TEST(Quad, CoveredLanesHaveTheFragmentsBitsAndHelpersExtrapolateThePlane) {
    std::mt19937 rng(33);
    std::uniform_real_distribution<double> ndc(-1.2, 1.2), wOf(0.2, 20.0), uvOf(-8.0, 8.0);
    const int width = 48, height = 40;
    int triangles = 0, covered = 0, helpers = 0;
    double worstHelper = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        ClipVertex v[3];
        for (ClipVertex& c : v) {
            const double w = wOf(rng);
            c.clip = {ndc(rng) * w, ndc(rng) * w, 0.5 * w, w};
            c.uv = {float(uvOf(rng)), float(uvOf(rng))};
        }
        SetupTriangle t;
        if (setupTriangle(v[0], v[1], v[2], width, height, CullMode::None, t) !=
            SetupOutcome::Emitted)
            continue;
        ++triangles;
        const float invArea = 1.0f / static_cast<float>(t.area2);
        for (int y = t.minY; y <= t.maxY; ++y)
            for (int x = t.minX; x <= t.maxX; ++x) {
                std::int64_t e[3];
                const bool inside = ownsSample(t, x * 256 + 128, y * 256 + 128, e);
                const QuadValues<glm::vec2> q = quadUv(t, 0, {x, y});
                const glm::vec2 own = q.lane[std::size_t(quadLane({x, y}))];
                if (inside) {
                    // The row loop's barycentrics (RowPlane) and the batch's interpolation
                    // (AttributeRow), as tile_rasterizer.h runs them for this pixel.
                    const RowPlane plane{double(e[1]), 0, double(e[2]), 0, invArea, 0, 0, 0};
                    const float l1 = plane.l1(0), l2 = plane.l2(0);
                    AttributeRow row;
                    row.interpolate(t, &l1, &l2, 1);
                    FragmentInput in;
                    row.input(0, in);
                    ASSERT_TRUE(sameBits(own, in.uv)) << "pixel " << x << "," << y;
                    ++covered;
                    continue;
                }
                // A helper lane: the plane extrapolated, within float rounding of the closed
                // form where the perspective divide is well conditioned.
                const glm::dvec2 want = closedFormUv(t, x, y);
                if (!std::isfinite(want.x) || std::abs(want.x) > 1e3 || std::abs(want.y) > 1e3)
                    continue;
                const double err =
                    std::max(std::abs(double(own.x) - want.x), std::abs(double(own.y) - want.y)) /
                    std::max(1.0, std::max(std::abs(want.x), std::abs(want.y)));
                worstHelper = std::max(worstHelper, err);
                ++helpers;
            }
    }
    std::cout << "[ measured ] quads: " << triangles << " triangles, " << covered
              << " covered lanes bit-identical to their fragments, " << helpers
              << " helper lanes within " << worstHelper << " (relative) of the closed form\n";
    EXPECT_GT(covered, 10000);
    EXPECT_GT(helpers, 10000);
    EXPECT_LT(worstHelper, 1e-3);
}

// Under an affine camera (w = 1 everywhere) uv is linear in the window: every quad's
// derivatives are the plane's gradient, and the coarse and fine ones agree to rounding.
TEST(Quad, AffineTrianglesHaveTheirGradientAsDerivatives) {
    ClipVertex v[3];
    v[0].clip = {-0.9, -0.8, 0.0, 1.0};
    v[1].clip = {0.7, -0.9, 0.0, 1.0};
    v[2].clip = {0.1, 0.9, 0.0, 1.0};
    v[0].uv = {0.0f, 0.0f};
    v[1].uv = {2.0f, 0.5f};
    v[2].uv = {-1.0f, 3.0f};
    SetupTriangle t;
    ASSERT_EQ(setupTriangle(v[0], v[1], v[2], 64, 64, CullMode::None, t), SetupOutcome::Emitted);
    // The gradient of the plane from three of its values one pixel apart, in double.
    const glm::dvec2 at = closedFormUv(t, 30, 30);
    const glm::dvec2 ddx = closedFormUv(t, 31, 30) - at, ddy = closedFormUv(t, 30, 31) - at;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const QuadValues<glm::vec2> q = quadUv(t, 0, {x, y});
            for (const DerivativePrecision p :
                 {DerivativePrecision::Coarse, DerivativePrecision::Fine}) {
                const glm::vec2 dx = q.dFdx(quadLane({x, y}), p), dy = q.dFdy(quadLane({x, y}), p);
                ASSERT_NEAR(dx.x, ddx.x, 1e-5) << x << "," << y;
                ASSERT_NEAR(dx.y, ddx.y, 1e-5) << x << "," << y;
                ASSERT_NEAR(dy.x, ddy.x, 1e-5) << x << "," << y;
                ASSERT_NEAR(dy.y, ddy.y, 1e-5) << x << "," << y;
            }
        }
}

}  // namespace
}  // namespace oitref
