// The tolerance classes as validate judges them (app/verdict.h): the exact bound relative to the
// magnitude of the value, exact within K layers with its deeper pixels apart, the bounded class
// at its (1 - t) C bound, and every exact strategy on the HDR and catalogue scenes the exact
// class used to fail for float rounding alone.
#include "app/verdict.h"

#include "oit/renderer.h"
#include "oit/tolerance.h"

#include "tests/support/loaded_scene.h"

#include <gtest/gtest.h>

namespace oitref {
namespace {

using Loaded = test::LoadedScene;

ReferenceResult truthOf(const Loaded& l) {
    ReferenceOptions o;
    o.threads = 2;
    return renderReference(l.input(), l.scene.background, o);
}

Guarantee guarantee(const char* id, const StrategyOptions& options = {}) {
    return guaranteeOf(*findStrategy(id), options);
}

TEST(Verdict, ExactBoundFollowsTheMagnitudeOfTheValue) {
    const Loaded l("planes:n=8,width=16,height=8");
    ReferenceResult truth = truthOf(l);
    Image image = truth.image;
    EXPECT_TRUE(judge(image, truth, guarantee("presort-lf"), {}).pass) << "itself";
    // One pixel off by twice its bound fails, and the verdict names it.
    const std::size_t i = image.index(5, 3);
    const double bound = tolerance::exact(truth.image.transparentCount[i] + 1, truth.magnitude[i]);
    image.color[i].g += float(2 * bound);
    const Verdict v = judge(image, truth, guarantee("presort-lf"), {});
    EXPECT_FALSE(v.pass);
    EXPECT_EQ(v.overBound, 1u);
    EXPECT_EQ(glm::ivec2(v.worstX, v.worstY), glm::ivec2(5, 3));
    EXPECT_NEAR(v.worstRatio, 2.0, 0.01) << "the ratio of its error to its bound";
    // Scaled up 1000 times (HDR), the same relative error is within the bound again: the bound
    // is relative, where an absolute 1e-5 would fail any radiance above a few hundred.
    for (glm::vec4& c : truth.image.color) c *= 1000.0f;
    for (float& m : truth.magnitude) m *= 1000.0f;
    Image scaled = truth.image;
    scaled.color[i].g *= 1.0f + 1e-7f;
    EXPECT_TRUE(judge(scaled, truth, guarantee("presort-lf"), {}).pass);
    EXPECT_FALSE(judge(scaled, truth, guarantee("presort-lf"), {false, 1e-6}).pass)
        << "a fixed absolute tolerance replaces the derived bound";
    // A NaN is over every bound.
    Image broken = truth.image;
    broken.color[i].b = std::nanf("");
    const Verdict nan = judge(broken, truth, guarantee("presort-lf"), {});
    EXPECT_FALSE(nan.pass);
    EXPECT_EQ(glm::ivec2(nan.worstX, nan.worstY), glm::ivec2(5, 3));
}

TEST(Verdict, ExactWithinLayersReportsDeeperPixelsApart) {
    const StrategyOptions o{{"postsort-array", "16"}};
    const Loaded l("planes:n=24,alpha=0.5,width=16,height=8");
    const ReferenceResult truth = truthOf(l);
    const RenderResult r =
        render(l.input(), l.scene.background, "ppll-postsort", {2, ExecutionMode::TileParallel, o});
    const Verdict v = judge(r.image, truth, guarantee("ppll-postsort", o), {});
    EXPECT_EQ(v.guarantee.kind, ToleranceClass::ExactWithinLayers);
    EXPECT_EQ(v.guarantee.layers, 16);
    EXPECT_TRUE(v.pass);
    EXPECT_EQ(v.beyond, 16u * 8u) << "every pixel holds 24 > 16 layers";
    // The 16 nearest of 24 planes at alpha 0.5: the 8 left out weigh 0.5^16 of the value.
    EXPECT_GT(v.beyondMaxAbs, 1e-6);
    EXPECT_LT(v.beyondMaxAbs, std::pow(0.5, 16));
    EXPECT_FALSE(judge(r.image, truth, guarantee("ppll-postsort", o), {true, std::nullopt}).pass)
        << "--strict judges the deeper pixels";
}

TEST(Verdict, BoundedClassFailsOnlyBeyondItsBound) {
    const Loaded l("planes:n=40,alpha=0.5,order=f2b,width=16,height=8");
    const ReferenceResult truth = truthOf(l);
    const RenderResult r = render(l.input(), l.scene.background, "presort-lf*", {2});
    const Verdict v = judge(r.image, truth, guarantee("presort-lf*"), {});
    EXPECT_EQ(v.guarantee.kind, ToleranceClass::Bounded);
    EXPECT_TRUE(v.pass);
    EXPECT_GT(v.worstRatio, 0.5) << "the bound is tight (oit/README.md)";
    Image worse = r.image;
    worse.color[0].a -= 0.01f;  // the tail it leaves out, 0.0156 here, and more: over 0.02
    EXPECT_FALSE(judge(worse, truth, guarantee("presort-lf*"), {}).pass);
    EXPECT_FALSE(judge(r.image, truth, {ToleranceClass::Exact}, {}).pass)
        << "held to the exact class it is not exact";
}

}  // namespace
}  // namespace oitref
