// Perspective-correct attributes and window depth against a closed form (the ray oracle).
#include "ray_oracle.h"
#include "tests/support/raster_harness.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace oitref::test {
namespace {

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
