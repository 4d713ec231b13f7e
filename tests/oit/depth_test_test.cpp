// Depth testing: the nearest opaque surface wins whatever the draw order, and transparent
// fragments behind it are hidden even when they are drawn first.
#include "oit/renderer.h"

#include <gtest/gtest.h>

namespace oitref {
namespace {

// Two quads over the whole viewport, at NDC depths zA and zB, drawn in the given order.
struct TwoQuads {
    Mesh a, b;
    std::vector<Material> materials;
    std::vector<Draw> draws;
    LightSet lights;

    TwoQuads(float zA, float alphaA, float zB, float alphaB, bool aFirst) {
        for (auto [m, z] : {std::pair{&a, zA}, std::pair{&b, zB}}) {
            m->positions = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
            m->indices = {0, 1, 2, 0, 2, 3};
        }
        UnlitMaterial ma, mb;
        ma.color = {1, 0, 0};
        ma.alpha.value = alphaA;
        mb.color = {0, 0, 1};
        mb.alpha.value = alphaB;
        materials = {ma, mb};
        const Draw da{&a, glm::mat4(1.0f), 0, 0}, db{&b, glm::mat4(1.0f), 1, 1};
        draws = aFirst ? std::vector{da, db} : std::vector{db, da};
    }
    RenderResult render(const char* strategy) const {
        FrameInput in;
        in.view.width = 40;
        in.view.height = 24;
        in.draws = draws;
        in.materials = materials;
        in.lights = &lights;
        return oitref::render(in, glm::vec4(0.0f), strategy, RenderOptions{1});
    }
};

TEST(DepthTest, NearestOpaqueWinsInEitherOrder) {
    for (const bool aFirst : {true, false}) {
        const RenderResult r = TwoQuads(-0.5f, 1.0f, 0.5f, 1.0f, aFirst).render("opaque");
        EXPECT_EQ(r.image.at(7, 9), glm::vec4(1, 0, 0, 1)) << "a is nearer; aFirst=" << aFirst;
        EXPECT_FLOAT_EQ(r.image.depth[0], 0.25f);
    }
}

TEST(DepthTest, TransparentBehindOpaqueIsHiddenInEitherOrder) {
    for (const bool aFirst : {true, false}) {
        // a: opaque red in front; b: transparent blue behind it.
        const RenderResult r = TwoQuads(-0.5f, 1.0f, 0.5f, 0.5f, aFirst).render("blend-unsorted");
        EXPECT_EQ(r.image.at(3, 3), glm::vec4(1, 0, 0, 1)) << "aFirst=" << aFirst;
        EXPECT_EQ(r.image.transparentCount[0], 0u);
    }
}

TEST(DepthTest, TransparentInFrontOfOpaqueBlendsInEitherOrder) {
    for (const bool aFirst : {true, false}) {
        // a: transparent red in front; b: opaque blue behind.
        const RenderResult r = TwoQuads(-0.5f, 0.25f, 0.5f, 1.0f, aFirst).render("blend-unsorted");
        EXPECT_EQ(r.image.at(3, 3), glm::vec4(0.25f, 0, 0.75f, 1)) << "aFirst=" << aFirst;
        EXPECT_EQ(r.image.transparentCount[0], 1u);
        EXPECT_FLOAT_EQ(r.image.depth[0], 0.75f) << "depth AOV holds the opaque surface";
    }
}

TEST(DepthTest, LensAlphaRoutesFragmentsPerPixel) {
    // The front quad is opaque outside a screen-space lens and see-through inside it (seed 000
    // Fig. 4): the same triangle feeds the opaque pass outside and the blend pass inside.
    for (const bool aFirst : {true, false}) {
        TwoQuads q(-0.5f, 1.0f, 0.5f, 1.0f, aFirst);
        AlphaProgram& lens = std::get<UnlitMaterial>(q.materials[0]).alpha;
        lens.kind = AlphaProgram::Kind::ScreenLens;
        lens.value = 1.0f;
        lens.lensAlpha = 0.25f;
        lens.lensCenter = {20.0f, 12.0f};
        lens.lensRadius = 6.0f;
        const RenderResult r = q.render("blend-unsorted");
        EXPECT_EQ(r.image.at(20, 12), glm::vec4(0.25f, 0, 0.75f, 1)) << "inside; aFirst=" << aFirst;
        EXPECT_EQ(r.image.at(2, 2), glm::vec4(1, 0, 0, 1)) << "outside; aFirst=" << aFirst;
        EXPECT_EQ(r.image.transparentCount[r.image.index(20, 12)], 1u);
        EXPECT_FLOAT_EQ(r.image.depth[r.image.index(20, 12)], 0.75f);
        EXPECT_FLOAT_EQ(r.image.depth[r.image.index(2, 2)], 0.25f);
    }
}

TEST(DepthTest, EqualDepthsAreOrderedByDrawIndex) {
    // Coplanar opaque quads: the earlier draw is in front by the total order.
    const RenderResult ab = TwoQuads(0.0f, 1.0f, 0.0f, 1.0f, true).render("opaque");
    const RenderResult ba = TwoQuads(0.0f, 1.0f, 0.0f, 1.0f, false).render("opaque");
    EXPECT_EQ(ab.image.at(0, 0), glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(ba.image.at(0, 0), glm::vec4(0, 0, 1, 1));
}

}  // namespace
}  // namespace oitref
