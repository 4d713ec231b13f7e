// Perspective-correct attributes and window depth against a closed form (the ray oracle), and
// the rounding of the window depth's plane against its bound.
#include "raster/row_plane.h"
#include "ray_oracle.h"
#include "tests/support/raster_harness.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

namespace oitref::test {
namespace {

// kPlaneDepthSlack bounds how far a covered pixel's window depth (RowPlane) lies above its
// triangle's largest vertex depth, on random triangles of every size: edge values whose exact
// barycentrics are in [0, 1], vertex depths in [0, 1] far apart and a few ulps apart. The
// rounding does go above the vertices now and then: the slack is needed.
TEST(Interpolation, PlaneDepthStaysWithinItsSlackOfTheVertices) {
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> bits(1, limits::kEdgeBits);
    int above = 0;
    double worst = 0;
    for (int trial = 0; trial < 1'000'000; ++trial) {
        const double area = std::max(1.0, std::floor(std::ldexp(0.5 + 0.5 * unit(rng), bits(rng))));
        // A third of the pixels at or next to vertex 1, where l1 rounds to about 1.
        const double e1 = trial % 3 == 0 ? std::max(0.0, area - std::floor(4 * unit(rng)))
                                         : std::floor(unit(rng) * area);
        const double e2 = std::floor(unit(rng) * (area - e1));
        const float base = trial % 2 ? 1.0f - float(unit(rng)) * 1e-3f : float(unit(rng));
        const float spread = trial % 3 == 0 ? 1.0f : trial % 3 == 1 ? 1e-3f : 1e-6f;
        float z[3];
        for (float& v : z) v = std::clamp(base + spread * float(unit(rng) - 0.5), 0.0f, 1.0f);
        const RowPlane plane{e1,   0,           e2,         0, 1.0f / static_cast<float>(area),
                             z[0], z[1] - z[0], z[2] - z[0]};
        const float depth = plane.depth(plane.l1(0), plane.l2(0));
        const float top = std::max({z[0], z[1], z[2]});
        ASSERT_LE(depth, top + kPlaneDepthSlack) << trial;
        above += depth > top ? 1 : 0;
        worst = std::max(worst, double(depth) - double(top));
    }
    EXPECT_GT(above, 0);
    std::cout << "[ measured ] plane depth: " << above << " of 1e6 above the vertices, by at most "
              << worst << " (slack " << kPlaneDepthSlack << ")\n";
}

TEST(Interpolation, PerspectiveCorrectUvAndDepthMatchClosedForm) {
    constexpr double fovY = 0.9;
    constexpr float n = 1.0f, f = 20.0f;
    View view = identityView(80, 60);
    view.clipFromView = glm::perspective(float(fovY), 80.0f / 60.0f, n, f);
    // A quad receding steeply in depth, so affine interpolation would be visibly wrong.
    const glm::dvec3 q[4] = {{-2, -1.5, -2.5}, {2, -1.5, -2.5}, {2, 1.5, -15}, {-2, 1.5, -15}};
    const glm::vec2 uv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    SimpleFrame frame =
        simpleFrame(view, {glm::vec3(q[0]), glm::vec3(q[1]), glm::vec3(q[2]), glm::vec3(q[3])},
                    {0, 1, 2, 0, 2, 3});
    frame.mesh.uvs.assign(uv, uv + 4);
    // The alpha program reads view depth, so the rasterizer interpolates attributes.
    std::get<UnlitMaterial>(frame.materials[0]).alpha.kind = AlphaProgram::Kind::ViewDepthFade;
    const CoverageResult r = rasterizeCoverage(frame.input());

    // Snapping moves each vertex by at most 1/512 px, so a value may differ from the exact
    // triangle's by its screen-space gradient times that distance; the check allows twice it.
    const glm::dvec3 tris[2][3] = {{q[0], q[1], q[2]}, {q[0], q[2], q[3]}};
    const glm::vec2 triUv[2][3] = {{uv[0], uv[1], uv[2]}, {uv[0], uv[2], uv[3]}};
    struct Exact {
        glm::dvec2 uv;
        double windowDepth, viewDepth;
    };
    const auto exact = [&](int t, int x, int y) {
        const RayHit h = *castPixelRay(x, y, view.width, view.height, fovY, tris[t]);
        const glm::dvec3 b = h.barycentric;
        const double zNdc = (f + n) / (f - n) - 2.0 * f * n / ((f - n) * h.viewDepth);
        return Exact{b.x * glm::dvec2(triUv[t][0]) + b.y * glm::dvec2(triUv[t][1]) +
                         b.z * glm::dvec2(triUv[t][2]),
                     0.5 * zNdc + 0.5, h.viewDepth};
    };
    int checked = 0, bad = 0;
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            if (r.at(x, y) != 1) continue;
            const FragmentInput& in = r.input(x, y);
            const int t = int(in.primitiveIndex);
            const auto hit = castPixelRay(x, y, view.width, view.height, fovY, tris[t]);
            // Samples within snapping distance of an edge may belong to the other triangle.
            if (!hit || minBarycentric(*hit) < 1e-2) continue;
            const Exact e = exact(t, x, y), ex = exact(t, x + 1, y), ey = exact(t, x, y + 1);
            const double reach = 2.0 / 512.0;
            const double uvTol =
                reach * (glm::length(ex.uv - e.uv) + glm::length(ey.uv - e.uv)) + 1e-6;
            const double zTol = reach * (std::abs(ex.windowDepth - e.windowDepth) +
                                         std::abs(ey.windowDepth - e.windowDepth)) +
                                2e-7;
            const double vTol = reach * (std::abs(ex.viewDepth - e.viewDepth) +
                                         std::abs(ey.viewDepth - e.viewDepth)) +
                                1e-5 * e.viewDepth;
            const double uvErr = glm::length(glm::dvec2(in.uv) - e.uv);
            const double zErr = std::abs(in.windowDepth - e.windowDepth);
            const double vErr = std::abs(in.viewDepth - e.viewDepth);
            if (uvErr > uvTol || zErr > zTol || vErr > vTol) {
                if (++bad <= 5)
                    ADD_FAILURE() << "pixel " << x << "," << y << ": uv error " << uvErr << " (tol "
                                  << uvTol << "), depth error " << zErr << " (tol " << zTol
                                  << "), view depth error " << vErr << " (tol " << vTol << ")";
            }
            ++checked;
        }
    EXPECT_GT(checked, 1000);
    EXPECT_EQ(bad, 0);
}

}  // namespace
}  // namespace oitref::test
