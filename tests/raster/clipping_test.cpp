// Near/far clipping and the guard band: a triangle through the camera plane renders exactly
// its visible part, vertices behind the camera produce no NaN, huge triangles do not overflow.
#include "ray_oracle.h"
#include "tests/support/raster_harness.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace oitref::test {
namespace {

constexpr double kFovY = 1.0;  // radians
constexpr float kNear = 0.5f, kFar = 40.0f;

View perspectiveView(int w, int h) {
    View v = identityView(w, h);
    v.clipFromView = glm::perspective(float(kFovY), float(w) / float(h), kNear, kFar);
    return v;  // viewFromWorld = identity: world is view space
}

// Compares the rasterized coverage with the ray oracle, allowing disagreement only where the
// oracle's hit is within a hair of the triangle's edge or of the near/far planes.
void expectMatchesOracle(const glm::dvec3 v[3], int& covered) {
    const View view = perspectiveView(96, 64);
    const SimpleFrame f =
        simpleFrame(view, {glm::vec3(v[0]), glm::vec3(v[1]), glm::vec3(v[2])}, {0, 1, 2});
    const CoverageResult r = rasterizeCoverage(f.input());
    int strict = 0;
    covered = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            const auto hit = castPixelRay(x, y, view.width, view.height, kFovY, v);
            const bool inside = hit && minBarycentric(*hit) >= 0 && hit->viewDepth >= kNear &&
                                hit->viewDepth <= kFar;
            const bool nearBoundary = hit && (std::abs(minBarycentric(*hit)) < 1e-3 ||
                                              std::abs(hit->viewDepth - kNear) < 1e-3 ||
                                              std::abs(hit->viewDepth - kFar) < 1e-2);
            const int c = r.at(x, y);
            ASSERT_LE(c, 1) << "pixel " << x << "," << y << " covered twice";
            if (c == 1) {
                ++covered;
                const FragmentInput& in = r.input(x, y);
                ASSERT_TRUE(std::isfinite(in.windowDepth));
                ASSERT_GE(in.windowDepth, 0.0f);
                ASSERT_LE(in.windowDepth, 1.0f);
            }
            if ((c == 1) != inside && !nearBoundary) ++strict;
        }
    EXPECT_EQ(strict, 0) << "pixels where coverage and the ray oracle disagree";
}

TEST(Clipper, TriangleThroughCameraPlaneRendersItsVisiblePart) {
    // A floor triangle with two vertices behind the camera (z > 0) and one far ahead.
    const glm::dvec3 v[3] = {{-6, -1, 4}, {6, -1, 4}, {0.5, -1, -30}};
    int covered = 0;
    expectMatchesOracle(v, covered);
    EXPECT_GT(covered, 500);
}

TEST(Clipper, TriangleCrossingFarPlaneIsCut) {
    const glm::dvec3 v[3] = {{-3, -1, -5}, {3, -1, -5}, {0, 30, -80}};
    int covered = 0;
    expectMatchesOracle(v, covered);
    EXPECT_GT(covered, 200);
}

TEST(Clipper, VertexAtCameraPlaneGivesNoNaN) {
    // One vertex on the camera plane (w = 0): it must be clipped away, never divided by.
    const glm::dvec3 v[3] = {{0, -1, 0}, {4, -1, -10}, {-4, -1, -10}};
    int covered = 0;
    expectMatchesOracle(v, covered);
    EXPECT_GT(covered, 50);
}

TEST(Clipper, SharedEdgesStayWatertightThroughTheNearPlane) {
    // A floor grid reaching behind the camera: many of its triangles are cut by the near
    // plane, and their fans' new vertices on shared edges must coincide exactly.
    const View view = perspectiveView(96, 64);
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    const int n = 12;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i)
            p.push_back({-6.0f + 12.0f * float(i) / n, -1.0f, 3.0f - 33.0f * float(j) / n});
    for (std::uint32_t j = 0; j < n; ++j)
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            idx.insert(idx.end(), {a, b, d, a, d, c});
        }
    const SimpleFrame f = simpleFrame(view, p, idx);
    const CoverageResult r = rasterizeCoverage(f.input());
    EXPECT_GT(r.geometry.clipped, 0u);
    // The floor's silhouette on screen: every ray below the far edge hits it in range. Count
    // holes and double coverage strictly inside it, away from its outer boundary.
    const glm::dvec3 floorA[3] = {{-6, -1, 3}, {6, -1, 3}, {6, -1, -30}};
    const glm::dvec3 floorB[3] = {{-6, -1, 3}, {6, -1, -30}, {-6, -1, -30}};
    int holes = 0, doubles = 0, inside = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            if (r.at(x, y) > 1) ++doubles;
            const auto a = castPixelRay(x, y, view.width, view.height, kFovY, floorA);
            const auto b = castPixelRay(x, y, view.width, view.height, kFovY, floorB);
            const auto interior = [](const std::optional<RayHit>& h) {
                return h && minBarycentric(*h) > 1e-3 && h->viewDepth > kNear + 1e-3 &&
                       h->viewDepth < kFar - 1e-2;
            };
            // Inside the floor: interior of one of its two big triangles, or on their shared
            // diagonal (hit by both with barycentrics >= 0).
            const bool onDiagonal = a && b && minBarycentric(*a) >= 0 && minBarycentric(*b) >= 0;
            if (!(interior(a) || interior(b) || onDiagonal)) continue;
            ++inside;
            if (r.at(x, y) == 0) ++holes;
        }
    EXPECT_GT(inside, 1000);
    EXPECT_EQ(holes, 0);
    EXPECT_EQ(doubles, 0);
}

TEST(Clipper, TriangleEntirelyBehindCameraDrawsNothing) {
    const View view = perspectiveView(64, 64);
    const SimpleFrame f = simpleFrame(view, {{-1, -1, 2}, {1, -1, 2}, {0, 1, 3}}, {0, 1, 2});
    const CoverageResult r = rasterizeCoverage(f.input());
    EXPECT_EQ(r.raster.generated, 0u);
    EXPECT_EQ(r.geometry.emitted, 0u);
}

TEST(Clipper, HugeTriangleIsClippedToGuardBandAndCoversViewportOnce) {
    const View view = identityView(64, 48);
    // NDC coordinates far beyond any fixed-point range: the guard band clip must bound them.
    const SimpleFrame f =
        simpleFrame(view, {{-1e6f, -1e6f, 0}, {1e6f, -1e6f, 0}, {0, 1e6f, 0}}, {0, 1, 2});
    const CoverageResult r = rasterizeCoverage(f.input());
    EXPECT_EQ(r.geometry.clipped, 1u);
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) ASSERT_EQ(r.at(x, y), 1) << x << "," << y;
}

}  // namespace
}  // namespace oitref::test
