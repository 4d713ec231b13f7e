// The light grid (shading/light_grid.h, built by raster/light_grid_builder.h): both builders are
// conservative, checked exhaustively at small resolutions: for every pixel centre's ray and every
// light, if the ray passes through the light's sphere in front of the near plane (where the light's
// radiance is non-zero), the light's bit is set in the pixel's cell.
#include "raster/light_grid_builder.h"
#include "shading/light_grid.h"
#include "shading/lighting.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

namespace oitref {
namespace {

struct Case {
    std::string name;
    View camera;
    double near = 0, far = 0;  // along the view axis, for the ray's extent
    bool orthographic = false;
};

Case perspective(int width, int height) {
    Case c{"perspective", {}, 0.5, 40.0, false};
    c.camera.viewFromWorld =
        glm::lookAt(glm::vec3(0.3f, 1.0f, 6.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    c.camera.clipFromView =
        glm::perspective(glm::radians(60.0f), float(width) / float(height), 0.5f, 40.0f);
    c.camera.width = width;
    c.camera.height = height;
    return c;
}

// An off-centre frustum: the analytic bounds must use the matrix, not a symmetric field of view.
Case offCentre(int width, int height) {
    Case c = perspective(width, height);
    c.name = "off-centre";
    c.camera.clipFromView = glm::frustum(-0.2f, 0.5f, -0.3f, 0.25f, 0.5f, 40.0f);
    return c;
}

Case orthographic(int width, int height) {
    Case c = perspective(width, height);
    c.name = "orthographic";
    c.orthographic = true;
    c.camera.clipFromView = glm::ortho(-4.0f, 4.0f, -3.0f, 3.0f, 0.5f, 40.0f);
    return c;
}

// Lights scattered around the view: many small ones, some straddling the near plane, some
// around the eye (the camera inside their sphere), some behind it and some unbounded.
LightSet randomLights(std::uint32_t seed, int count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    LightSet lights;
    const glm::vec3 eye(0.3f, 1.0f, 6.0f);
    for (int i = 0; i < count; ++i) {
        PointLight l;
        const int kind = i % 10;
        if (kind == 0)
            l.position = eye + 0.6f * glm::vec3(u(rng), u(rng), u(rng));  // around the eye
        else if (kind == 1)
            l.position = eye + glm::vec3(u(rng), u(rng), -0.5f + 0.3f * u(rng));  // at near
        else
            l.position = glm::vec3(6.0f * u(rng), 5.0f * u(rng), 8.0f * u(rng));
        l.range = kind == 9 && i % 30 == 9 ? 0.0f : 0.2f + 1.5f * (u(rng) + 1.0f);
        lights.points.push_back(l);
    }
    SpotLight s;
    s.position = {1.0f, 2.0f, 0.0f};
    s.range = 3.0f;
    lights.spots.push_back(s);
    return lights;
}

// The world-space ray through pixel (x, y)'s centre, from the near to the far plane.
void pixelRay(const Case& c, int x, int y, glm::dvec3& from, glm::dvec3& to) {
    const glm::dmat4 clipFromWorld =
        glm::dmat4(c.camera.clipFromView) * glm::dmat4(c.camera.viewFromWorld);
    const glm::dmat4 worldFromClip = glm::inverse(clipFromWorld);
    const double nx = (x + 0.5) / c.camera.width * 2.0 - 1.0;
    const double ny = 1.0 - (y + 0.5) / c.camera.height * 2.0;
    const glm::dvec4 a = worldFromClip * glm::dvec4(nx, ny, -1.0, 1.0);
    const glm::dvec4 b = worldFromClip * glm::dvec4(nx, ny, 1.0, 1.0);
    from = glm::dvec3(a) / a.w;
    to = glm::dvec3(b) / b.w;
}

// True when the segment passes through the open ball: some point of it is lit.
bool segmentEntersBall(const glm::dvec3& from, const glm::dvec3& to, const glm::dvec3& centre,
                       double radius) {
    const glm::dvec3 d = to - from;
    const double t = glm::clamp(glm::dot(centre - from, d) / glm::dot(d, d), 0.0, 1.0);
    return glm::distance(from + t * d, centre) < radius;
}

bool bitSet(const LightGrid& grid, int cx, int cy, std::uint32_t sceneLight) {
    const LightCell cell = grid.cellAt(cx, cy);
    for (int k = 0; k < cell.layers; ++k)
        for (std::uint32_t w = cell.words[k]; w != 0; w &= w - 1)
            if (cell.local[std::size_t(k) * 32 + std::countr_zero(w)] == sceneLight) return true;
    return false;
}

class Conservative : public testing::TestWithParam<LightCulling> {};

TEST_P(Conservative, EveryLightThatReachesAPixelHasItsBit) {
    const int width = 48, height = 36;
    const LightSet lights = randomLights(7, 300);
    for (const Case& c :
         {perspective(width, height), offCentre(width, height), orthographic(width, height)}) {
        for (const int cellSize : {1, 8, 16}) {
            LightGrid grid;
            buildLightGrid(grid, lights, c.camera, {GetParam(), cellSize});
            ASSERT_EQ(grid.layers(), int((grid.gridLights() + 31) / 32));
            int lit = 0, missing = 0;
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    glm::dvec3 from, to;
                    pixelRay(c, x, y, from, to);
                    for (std::uint32_t i = 0; i < lights.localCount(); ++i) {
                        const bool point = i < lights.points.size();
                        const glm::vec3 p = point ? lights.points[i].position
                                                  : lights.spots[i - lights.points.size()].position;
                        const float range = point ? lights.points[i].range : lights.spots[0].range;
                        if (range > 0.0f && !segmentEntersBall(from, to, glm::dvec3(p), range))
                            continue;
                        ++lit;
                        if (!bitSet(grid, x / cellSize, y / cellSize, i)) ++missing;
                    }
                }
            EXPECT_EQ(missing, 0) << c.name << ", cells of " << cellSize << ": " << lit
                                  << " lit (pixel, light) pairs";
            EXPECT_GT(lit, 1000) << c.name;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Builders, Conservative,
                         testing::Values(LightCulling::Raster, LightCulling::Analytic),
                         [](const auto& p) { return std::string(lightCullingName(p.param)); });

// Depth slices (clustered culling): every point of a pixel's ray inside a light's sphere has
// the light's bit in the slice of its own window depth. Points are taken along the part of
// the ray inside the sphere, at the window depth the projection gives them.
class ConservativeInDepth : public testing::TestWithParam<LightCulling> {};

TEST_P(ConservativeInDepth, EveryLitPointHasItsBitInItsSlice) {
    const int width = 40, height = 30;
    const LightSet lights = randomLights(11, 200);
    for (const Case& c : {perspective(width, height), orthographic(width, height)}) {
        LightGrid grid;
        buildLightGrid(grid, lights, c.camera, {GetParam(), 8, 24});
        ASSERT_EQ(grid.slices(), 24) << c.name;
        const glm::dmat4 clipFromWorld =
            glm::dmat4(c.camera.clipFromView) * glm::dmat4(c.camera.viewFromWorld);
        int lit = 0, missing = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                glm::dvec3 from, to;
                pixelRay(c, x, y, from, to);
                const glm::dvec3 d = to - from;
                for (std::uint32_t i = 0; i < lights.points.size(); ++i) {
                    const PointLight& l = lights.points[i];
                    if (l.range == 0.0f) continue;
                    // The chord of the ray inside the ball: t in [t0, t1].
                    const glm::dvec3 m = from - glm::dvec3(l.position);
                    const double a = glm::dot(d, d), b = glm::dot(m, d);
                    const double disc = b * b - a * (glm::dot(m, m) - double(l.range) * l.range);
                    if (disc <= 0.0) continue;
                    const double t0 = std::max((-b - std::sqrt(disc)) / a, 0.0);
                    const double t1 = std::min((-b + std::sqrt(disc)) / a, 1.0);
                    for (int k = 0; k <= 16 && t0 < t1; ++k) {
                        const double t = t0 + (t1 - t0) * (0.001 + 0.998 * k / 16.0);
                        const glm::dvec4 clip = clipFromWorld * glm::dvec4(from + t * d, 1.0);
                        const float depth = float(0.5 * clip.z / clip.w + 0.5);
                        const LightCell cell =
                            grid.cellAt(x / 8, y / 8).inSlice(grid.sliceOf(depth));
                        bool found = false;
                        for (int w = 0; w < cell.layers; ++w)
                            for (std::uint32_t bits = cell.words[w]; bits != 0; bits &= bits - 1)
                                found |=
                                    cell.local[std::size_t(w) * 32 + std::countr_zero(bits)] == i;
                        ++lit;
                        missing += found ? 0 : 1;
                    }
                }
            }
        EXPECT_EQ(missing, 0) << c.name << ": " << lit << " lit points";
        EXPECT_GT(lit, 1000) << c.name;
        // Slicing culls: a slice holds fewer lights than its whole cell.
        double inCells = 0, inSlices = 0;
        for (int cy = 0; cy < grid.cellsY(); ++cy)
            for (int cx = 0; cx < grid.cellsX(); ++cx) {
                inCells += grid.lightsInCell(cx, cy);
                for (int k = 0; k < grid.slices(); ++k) inSlices += grid.lightsInSlice(cx, cy, k);
            }
        EXPECT_LT(inSlices / grid.slices(), 0.5 * inCells) << c.name;
    }
}

INSTANTIATE_TEST_SUITE_P(Builders, ConservativeInDepth,
                         testing::Values(LightCulling::Raster, LightCulling::Analytic),
                         [](const auto& p) { return std::string(lightCullingName(p.param)); });

// Culling does cull: small lights set few bits, and lights that cannot reach the view are not
// numbered at all (seed 000: "not all scene lights, but only those visible for the current
// view, are enumerated").
TEST(LightGrid, CullsAndNumbersOnlyVisibleLights) {
    const Case c = perspective(64, 64);
    LightSet lights;
    for (int i = 0; i < 40; ++i)
        lights.points.push_back(
            {glm::vec3(-3.0f + 0.15f * float(i), 0.0f, 0.0f), glm::vec3(1.0f), 1.0f, 0.1f});
    lights.points.push_back({glm::vec3(0.0f, 0.0f, 20.0f), glm::vec3(1.0f), 1.0f, 1.0f});  // behind
    lights.points.push_back({glm::vec3(0.0f, 0.0f, -100.0f), glm::vec3(1.0f), 1.0f, 1.0f});  // far
    for (const LightCulling culling : {LightCulling::Raster, LightCulling::Analytic}) {
        LightGrid grid;
        buildLightGrid(grid, lights, c.camera, {culling, 8});
        EXPECT_EQ(grid.gridLights(), 40u) << lightCullingName(culling);
        EXPECT_EQ(grid.layers(), 2);
        int bits = 0, most = 0;
        for (int cy = 0; cy < grid.cellsY(); ++cy)
            for (int cx = 0; cx < grid.cellsX(); ++cx) {
                bits += grid.lightsInCell(cx, cy);
                most = std::max(most, grid.lightsInCell(cx, cy));
            }
        // 40 lights of radius 0.1 at distance ~6 cover a few 8-pixel cells each.
        EXPECT_GT(bits, 40) << lightCullingName(culling);
        EXPECT_LT(bits, 40 * 9) << lightCullingName(culling);
        EXPECT_LT(most, 12) << lightCullingName(culling);
    }
    LightGrid none;
    buildLightGrid(none, lights, c.camera, {LightCulling::None, 8});
    EXPECT_EQ(none.lightsInCell(3, 5), 40);
}

TEST(LightGrid, RejectsAbsurdSettings) {
    const Case c = perspective(32, 32);
    const LightSet lights = randomLights(3, 10);
    LightGrid grid;
    EXPECT_THROW(buildLightGrid(grid, lights, c.camera, {LightCulling::Raster, 0}),
                 std::invalid_argument);
    EXPECT_THROW(buildLightGrid(grid, lights, c.camera, {LightCulling::Raster, 16, 65}),
                 std::invalid_argument);
    EXPECT_NO_THROW(buildLightGrid(grid, lights, c.camera, {LightCulling::Raster, 16, 64}));
}

// A cell visits its lights as LightSet does all of them: local lights in ascending order, then
// the directional ones, so a sum over them adds the same terms in the same order.
TEST(LightGrid, CellVisitsItsLightsInTheSetsOrder) {
    const Case c = perspective(32, 32);
    LightSet lights;
    for (int i = 0; i < 70; ++i)
        lights.points.push_back(
            {glm::vec3(0.01f * float(i), 0.0f, 0.0f), glm::vec3(1.0f), float(i + 1), 50.0f});
    lights.directionals.push_back({glm::vec3(0, -1, 0), glm::vec3(1.0f), 1000.0f});
    LightGrid grid;
    buildLightGrid(grid, lights, c.camera, {LightCulling::Analytic, 16});
    std::vector<float> seen, all;
    const auto radiance = [](std::vector<float>& out) {
        return [&out](const auto& light) {
            out.push_back(lighting::sampleLight(light, glm::vec3(0.0f)).radiance.x);
        };
    };
    grid.cellAt(1, 1).forEachLight(radiance(seen));
    lights.forEachLight(radiance(all));
    EXPECT_EQ(seen, all);
}

}  // namespace
}  // namespace oitref
