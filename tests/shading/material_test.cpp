// Materials and lights against closed forms.
#include "shading/material.h"

#include <gtest/gtest.h>

#include <cmath>

namespace oitref {
namespace {

FragmentInput facingUp() {
    FragmentInput in;
    in.worldPosition = glm::vec3(0.0f);
    in.normal = glm::vec3(0.0f, 0.0f, 2.0f);  // interpolated normals need not be unit
    return in;
}

LightSet pointLight(glm::vec3 position, float intensity, float range = 0.0f) {
    LightSet lights;
    lights.points.push_back({position, glm::vec3(1.0f), intensity, range});
    return lights;
}

TEST(Lambert, PointLightOfIntensityPiAtUnitDistanceGivesRadianceOfBaseColour) {
    LambertMaterial m;
    m.color = glm::vec3(1.0f, 0.5f, 0.25f);
    const ShadedFragment f =
        shade(m, facingUp(), pointLight({0, 0, 1}, float(M_PI)), glm::vec3(0, 0, 5));
    EXPECT_NEAR(f.color.r, 1.0f, 1e-6f);
    EXPECT_NEAR(f.color.g, 0.5f, 1e-6f);
    EXPECT_NEAR(f.color.b, 0.25f, 1e-6f);
}

TEST(Lambert, CosineAndInverseSquareFalloff) {
    LambertMaterial m;
    // At 60 degrees from the normal and distance 2: cos = 1/2, 1/d^2 = 1/4.
    const glm::vec3 p(2.0f * std::sin(float(M_PI) / 3), 0.0f, 2.0f * std::cos(float(M_PI) / 3));
    const ShadedFragment f = shade(m, facingUp(), pointLight(p, float(M_PI)), glm::vec3(0, 0, 5));
    EXPECT_NEAR(f.color.r, 0.125f, 1e-6f);
}

TEST(Lambert, DirectionalLightOfIntensityPiGivesRadianceOfBaseColour) {
    LambertMaterial m;
    m.color = glm::vec3(0.5f);
    LightSet lights;
    // Travelling down onto a surface facing up, then at 60 degrees (cos = 1/2).
    lights.directionals.push_back({{0.0f, 0.0f, -1.0f}, glm::vec3(1.0f), float(M_PI)});
    EXPECT_NEAR(shade(m, facingUp(), lights, glm::vec3(0, 0, 5)).color.r, 0.5f, 1e-6f);
    lights.directionals[0].direction = {-std::sin(float(M_PI) / 3), 0.0f,
                                        -std::cos(float(M_PI) / 3)};
    EXPECT_NEAR(shade(m, facingUp(), lights, glm::vec3(0, 0, 5)).color.r, 0.25f, 1e-6f);
}

TEST(Lambert, LightBehindSurfaceOrBeyondRangeGivesOnlyAmbient) {
    LambertMaterial m;
    LightSet behind = pointLight({0, 0, -1}, 10.0f);
    behind.ambient = glm::vec3(0.1f);
    EXPECT_NEAR(shade(m, facingUp(), behind, glm::vec3(0, 0, 5)).color.r, 0.1f, 1e-7f);
    EXPECT_EQ(shade(m, facingUp(), pointLight({0, 0, 3}, 10.0f, 2.0f), {0, 0, 5}).color,
              glm::vec3(0.0f));
    EXPECT_GT(shade(m, facingUp(), pointLight({0, 0, 1}, 10.0f, 2.0f), {0, 0, 5}).color.r, 0.0f);
}

TEST(Lambert, BackFacesAreLitFromTheViewersSide) {
    LambertMaterial m;
    m.cull = CullMode::None;
    FragmentInput in = facingUp();
    in.frontFacing = false;  // the viewer sees the side the normal points away from
    const LightSet below = pointLight({0, 0, -1}, float(M_PI));
    EXPECT_NEAR(shade(m, in, below, glm::vec3(0, 0, -5)).color.r, 1.0f, 1e-6f);
}

TEST(BlinnPhong, SpecularPeakMatchesNormalisedLobe) {
    BlinnPhongMaterial m;
    m.color = glm::vec3(0.0f);
    m.specular = glm::vec3(1.0f);
    m.shininess = 16.0f;
    // Light and eye both along the normal: h = n, so the lobe is at its peak (n+8)/(8 pi).
    const ShadedFragment f = shade(m, facingUp(), pointLight({0, 0, 1}, 1.0f), glm::vec3(0, 0, 4));
    EXPECT_NEAR(f.color.r, (16.0f + 8.0f) / (8.0f * float(M_PI)), 1e-5f);
}

TEST(Unlit, IsColourPlusEmissiveWhateverTheLights) {
    UnlitMaterial m;
    m.color = glm::vec3(0.25f);
    m.emissive = glm::vec3(0.5f, 0.0f, 0.0f);
    m.alpha.value = 0.3f;
    const ShadedFragment f =
        shade(m, facingUp(), pointLight({0, 0, 1}, 100.0f), glm::vec3(0, 0, 4));
    EXPECT_EQ(f.color, glm::vec3(0.75f, 0.25f, 0.25f));
    EXPECT_FLOAT_EQ(f.alpha, 0.3f);
    EXPECT_FALSE(f.opaque());
    const glm::vec4 p = f.premultiplied();
    const glm::vec4 expected(0.225f, 0.075f, 0.075f, 0.3f);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(p[k], expected[k], 1e-7f) << "channel " << k;
}

TEST(Material, AlphaBelowCutoffDiscards) {
    UnlitMaterial m;
    m.alpha.value = 0.2f;
    m.alphaCutoff = 0.25f;
    EXPECT_TRUE(shade(m, facingUp(), LightSet{}, glm::vec3(0.0f)).discarded);
    m.alpha.value = 0.25f;
    EXPECT_FALSE(shade(m, facingUp(), LightSet{}, glm::vec3(0.0f)).discarded);
}

TEST(Material, OpacityClassComesFromTheAlphaProgram) {
    UnlitMaterial m;
    EXPECT_EQ(opacityOf(m), Opacity::AlwaysOpaque);
    m.alpha.value = 0.99f;
    EXPECT_EQ(opacityOf(m), Opacity::NeverOpaque);
    m.alpha.kind = AlphaProgram::Kind::ViewDepthFade;
    EXPECT_EQ(opacityOf(m), Opacity::Varies);
    EXPECT_TRUE(readsAttributes(m));
}

TEST(AlphaProgram, ViewDepthFadeIsLinearBetweenItsDepths) {
    AlphaProgram a;
    a.kind = AlphaProgram::Kind::ViewDepthFade;
    a.nearDepth = 2.0f;
    a.farDepth = 6.0f;
    a.nearAlpha = 1.0f;
    a.farAlpha = 0.2f;
    FragmentInput in;
    for (const auto& [depth, alpha] :
         {std::pair{1.0f, 1.0f}, {2.0f, 1.0f}, {4.0f, 0.6f}, {6.0f, 0.2f}, {9.0f, 0.2f}}) {
        in.viewDepth = depth;
        EXPECT_NEAR(a.evaluate(in), alpha, 1e-6f) << "depth " << depth;
    }
}

TEST(AlphaProgram, ScreenLensIsSeeThroughInsideItsCircle) {
    AlphaProgram a;
    a.kind = AlphaProgram::Kind::ScreenLens;
    a.value = 1.0f;
    a.lensAlpha = 0.1f;
    a.lensCenter = {50.0f, 40.0f};
    a.lensRadius = 10.0f;
    FragmentInput in;
    in.pixel = {49, 39};  // centre (49.5, 39.5)
    EXPECT_FLOAT_EQ(a.evaluate(in), 0.1f);
    in.pixel = {70, 39};
    EXPECT_FLOAT_EQ(a.evaluate(in), 1.0f);
    a.lensFeather = 10.0f;
    in.pixel = {64, 39};  // centre 14.5 px away: 45 % of the way through the feather
    EXPECT_NEAR(a.evaluate(in), 0.1f + 0.9f * 0.45f, 1e-3f);
}

}  // namespace
}  // namespace oitref
