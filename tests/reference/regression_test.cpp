// Named regression tests for ground-truth defects found from outside (regressions/README.md):
// each scene against the brute-force oracle on every pixel, and presort-lf (exact) against the
// reference within the exact class's tolerance, and the pixel that was wrong covered again.
#include "tests/reference/oracle_check.h"
#include "tests/support/loaded_scene.h"

#include "oit/renderer.h"
#include "oit/tolerance.h"

#include <gtest/gtest.h>

#include <string>

namespace oitref {
namespace {

struct Reproducer {
    const char* name;
    std::string spec;
    glm::ivec2 pixel;  // where the reference had gone wrong
    int lostSurfaces;  // surfaces it had lost there
};

std::string regression(const char* file) {
    return std::string(OITREF_SOURCE_DIR) + "/tests/reference/regressions/" + file;
}

class ReferenceRegression : public testing::TestWithParam<Reproducer> {};

TEST_P(ReferenceRegression, MatchesTheOracleAndAnExactStrategy) {
    const Reproducer& c = GetParam();
    const test::LoadedScene l(c.spec);
    ReferenceOptions options;
    options.recordSurfaces = true;
    options.threads = 2;
    const ReferenceResult ref = renderReference(l.input(), l.scene.background, options);
    const test::OracleResult oracle = test::renderOracle(l.input(), l.scene.background);
    double worst = 0;
    int wrong = 0;
    for (std::size_t i = 0; i < ref.surfaces.size(); ++i)
        if (const auto what = test::comparePixel(ref, oracle, i, glm::dvec4(l.scene.background),
                                                 test::Shading::Constant, worst);
            what && ++wrong <= 3)
            ADD_FAILURE() << c.name << ": pixel " << i % std::size_t(l.scene.camera.width) << ","
                          << i / std::size_t(l.scene.camera.width) << ": " << *what;
    EXPECT_EQ(wrong, 0) << c.name;
    const std::size_t at = ref.image.index(c.pixel.x, c.pixel.y);
    EXPECT_GE(int(ref.surfaces[at].size()), c.lostSurfaces) << c.name << ": the lost pixel";

    const RenderResult lf = render(l.input(), l.scene.background, "presort-lf", {2});
    int over = 0;
    for (std::size_t i = 0; i < ref.image.color.size(); ++i) {
        const double bound = tolerance::exact(ref.image.transparentCount[i] + 1, ref.magnitude[i]);
        for (int k = 0; k < 4; ++k)
            over += std::abs(double(lf.image.color[i][k]) - double(ref.image.color[i][k])) > bound;
    }
    EXPECT_EQ(over, 0) << c.name << ": presort-lf against the reference";
}

INSTANTIATE_TEST_SUITE_P(
    Reproducers, ReferenceRegression,
    testing::Values(Reproducer{"RefMiss1Tri", regression("ref-miss-1tri.json"), {53, 213}, 1},
                    Reproducer{"RefMissTopRow", regression("ref-miss-toprow.json"), {0, 0}, 1},
                    Reproducer{"RefMissFan", regression("ref-miss-fan.json"), {44, 12}, 1},
                    Reproducer{
                        "RefMissPerspStrip", regression("ref-miss-persp-strip.json"), {0, 5}, 1},
                    Reproducer{"SoupSeed2", "soup:seed=2", {849, 513}, 1},
                    Reproducer{"SoupSeed3", "soup:seed=3", {705, 795}, 1}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace oitref
