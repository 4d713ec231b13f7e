// The framebuffer-blending strategies on the planes scene, whose exact answer has a closed
// form (docs/scene-format.md "Built-in scenes", planes): every pixel is the front-to-back over of
// quads 0 ... N-1.
#include "tests/support/planes.h"

#include <gtest/gtest.h>

#include <string>

namespace oitref {
namespace {

using test::closedFormOver;
using test::expectWithin;
using test::planeColor;
using test::renderPlanes;

TEST(BlendUnsorted, PlanesBackToFrontMatchesClosedForm) {
    for (const int n : {1, 4, 16, 64})
        for (const double a : {0.3, 0.5, 0.8}) {
            const std::string params = "n=" + std::to_string(n) + ",alpha=" + std::to_string(a) +
                                       ",order=b2f,width=128,height=96";
            const RenderResult r = renderPlanes(params, "blend-unsorted");
            expectWithin(r.image, closedFormOver(n, a), 1e-6, params);
            EXPECT_EQ(r.stats.raster.stored, std::uint64_t(n) * 128 * 96) << params;
        }
}

TEST(BlendUnsorted, PlanesDefaultSceneMatchesClosedFormAtFullSize) {
    const RenderResult r = renderPlanes("n=16,alpha=0.5,order=b2f", "blend-unsorted");
    ASSERT_EQ(r.image.width, 1024);
    ASSERT_EQ(r.image.height, 1024);
    expectWithin(r.image, closedFormOver(16, 0.5), 1e-6);
    for (const std::uint32_t c : r.image.transparentCount) ASSERT_EQ(c, 16u);
}

TEST(BlendUnsorted, PlanesFrontToBackIsWrong) {
    // Drawn nearest first, over blending puts each farther quad on top: unsorted blending is
    // order-dependent, and the error is large, not rounding.
    const RenderResult r =
        renderPlanes("n=16,alpha=0.5,order=f2b,width=64,height=64", "blend-unsorted");
    const double err = test::maxErrorTo(r.image, closedFormOver(16, 0.5));
    EXPECT_GT(err, 0.05) << "f2b order should not match the exact composite";
    std::cout << "[ measured ] blend-unsorted on planes-16 f2b: max error " << err << "\n";
}

// Quad 0 of planes is black, so two quads show quad 1's colour unweighted by alpha.
TEST(Additive, PlanesAddColourUnweightedByAlpha) {
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r = renderPlanes(
            std::string("n=2,alpha=0.5,width=16,height=16,order=") + order, "additive");
        const glm::dvec4 c1 = planeColor(1, 0.5);
        expectWithin(r.image, {c1.r, c1.g, c1.b, 0.75}, 1e-6, order);
    }
}

TEST(Additive, PlanesIsOrderIndependentAndSaturates) {
    const RenderResult b2f =
        renderPlanes("n=16,alpha=0.5,order=b2f,width=32,height=32", "additive");
    const RenderResult f2b =
        renderPlanes("n=16,alpha=0.5,order=f2b,width=32,height=32", "additive");
    glm::dvec3 sum(0.0);
    for (int i = 0; i < 16; ++i) sum += glm::dvec3(planeColor(i, 0.5));
    const glm::dvec4 expected(glm::min(sum, glm::dvec3(1.0)), 1.0 - std::pow(0.5, 16));
    expectWithin(b2f.image, expected, 1e-6, "b2f");
    expectWithin(f2b.image, expected, 1e-6, "f2b");
}

// planes' quad 0 is black, so this product is zero in colour: it checks order independence
// and coverage; FiltersMultiplyColourAndKeepCoverage checks the colour.
TEST(Multiplicative, PlanesOverWhiteIsTheProductOfColours) {
    const glm::vec4 white(1.0f);
    const RenderResult b2f =
        renderPlanes("n=8,alpha=0.5,order=b2f,width=32,height=32", "multiplicative", white);
    const RenderResult f2b =
        renderPlanes("n=8,alpha=0.5,order=f2b,width=32,height=32", "multiplicative", white);
    glm::dvec4 product(1.0);
    for (int i = 0; i < 8; ++i) product *= glm::dvec4(glm::dvec3(planeColor(i, 0.5)), 1.0);
    expectWithin(b2f.image, product, 1e-6, "b2f");
    expectWithin(f2b.image, product, 1e-6, "f2b");
}

TEST(Multiplicative, FiltersMultiplyColourAndKeepCoverage) {
    Mesh a, b;
    for (auto [m, z] : {std::pair{&a, -0.5f}, std::pair{&b, 0.5f}}) {
        m->positions = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
        m->indices = {0, 1, 2, 0, 2, 3};
    }
    UnlitMaterial ma, mb;
    ma.color = {0.5f, 0.8f, 1.0f};
    ma.alpha.value = 0.5f;
    mb.color = {0.25f, 0.5f, 0.9f};
    mb.alpha.value = 0.2f;
    const std::vector<Material> materials = {ma, mb};
    const std::vector<Draw> draws = {{&a, glm::mat4(1.0f), 0, 0}, {&b, glm::mat4(1.0f), 1, 1}};
    const LightSet lights;
    FrameInput in;
    in.view.width = 8;
    in.view.height = 8;
    in.draws = draws;
    in.materials = materials;
    in.lights = &lights;
    const RenderResult r = render(in, glm::vec4(1.0f), "multiplicative", RenderOptions{0});
    expectWithin(r.image, {0.5 * 0.25, 0.8 * 0.5, 1.0 * 0.9, 1.0}, 1e-7);
}

TEST(Multiplicative, BlackBackgroundStaysBlack) {
    const RenderResult r = renderPlanes("n=8,width=16,height=16", "multiplicative");
    expectWithin(r.image, glm::dvec4(0.0), 0.0);
}

TEST(Opaque, PlanesShowTheNearestQuadWhateverTheOrder) {
    for (const char* order : {"b2f", "f2b"}) {
        const RenderResult r =
            renderPlanes(std::string("n=16,width=32,height=32,order=") + order, "opaque");
        const glm::dvec4 nearest = planeColor(0, 1.0);
        expectWithin(r.image, nearest, 0.0, order);
        const double z0 = 0.5 * (-0.9 + 1.8 * 0.5 / 16) + 0.5;
        for (const float d : r.image.depth) ASSERT_NEAR(d, z0, 1e-7) << order;
    }
}

}  // namespace
}  // namespace oitref
