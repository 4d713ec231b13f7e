// Face culling per material and the front-facing flag.
#include "tests/support/raster_harness.h"

#include <gtest/gtest.h>

namespace oitref::test {
namespace {

// Counter-clockwise in NDC (y up) is front-facing, as in OpenGL.
const std::vector<glm::vec3> kCcw = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0, 0.5f, 0}};
const std::vector<glm::vec3> kCw = {{-0.5f, -0.5f, 0}, {0, 0.5f, 0}, {0.5f, -0.5f, 0}};

CoverageResult draw(const std::vector<glm::vec3>& p, CullMode cull) {
    return rasterizeCoverage(simpleFrame(identityView(32, 32), p, {0, 1, 2}, cull).input());
}

TEST(Culling, BackFacesAreCulledByDefaultMaterials) {
    EXPECT_GT(draw(kCcw, CullMode::Back).raster.generated, 0u);
    const CoverageResult back = draw(kCw, CullMode::Back);
    EXPECT_EQ(back.raster.generated, 0u);
    EXPECT_EQ(back.geometry.culled, 1u);
}

TEST(Culling, FrontCullingKeepsOnlyBackFaces) {
    EXPECT_EQ(draw(kCcw, CullMode::Front).raster.generated, 0u);
    EXPECT_GT(draw(kCw, CullMode::Front).raster.generated, 0u);
}

TEST(Culling, TwoSidedDrawsBothAndReportsFacing) {
    const CoverageResult front = draw(kCcw, CullMode::None);
    const CoverageResult back = draw(kCw, CullMode::None);
    EXPECT_EQ(front.count, back.count) << "both windings cover the same pixels";
    EXPECT_TRUE(front.input(16, 16).frontFacing);
    EXPECT_FALSE(back.input(16, 16).frontFacing);
}

TEST(Culling, ZeroAreaTrianglesAreDropped) {
    const CoverageResult r =
        draw({{-0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {0.0f, 0.0f, 0}}, CullMode::None);
    EXPECT_EQ(r.geometry.degenerate, 1u);
    EXPECT_EQ(r.raster.generated, 0u);
}

}  // namespace
}  // namespace oitref::test
