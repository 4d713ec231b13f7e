// Materials and lights against closed forms.
#include "shading/lighting.h"
#include "shading/material.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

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

// A 2x1 texture whose left texel is (1, 0.5, 0.25) at alpha 0.5 and right texel opaque white,
// sampled nearest at level 0 (magnified): a fragment reads exactly one texel.
TextureSlot twoTexels() {
    TextureSlot slot;
    slot.texture = std::make_shared<const Texture>(
        Texture::fromFloats(2, 1, {1.0f, 0.5f, 0.25f, 0.5f, 1.0f, 1.0f, 1.0f, 1.0f}, false));
    slot.sampler.magFilter = slot.sampler.minFilter = TexelFilter::Nearest;
    return slot;
}
FragmentInput at(float u) {
    FragmentInput in = facingUp();
    in.uv = {u, 0.5f};
    in.uvQuad = {{in.uv, in.uv, in.uv, in.uv}};  // zero derivatives: magnified
    return in;
}

// glTF's base colour: factor times texel, colour and alpha; the alpha program's value times
// the texel's alpha.
TEST(Material, TextureMultipliesTheColourAndTheAlpha) {
    UnlitMaterial m;
    m.color = {0.5f, 1.0f, 2.0f};
    m.alpha.value = 0.8f;
    m.baseColorTexture = twoTexels();
    const Surface left = evaluateSurface(m, at(0.25f)), right = evaluateSurface(m, at(0.75f));
    EXPECT_EQ(left.baseColor, glm::vec3(0.5f, 0.5f, 0.5f));
    EXPECT_EQ(left.alpha, 0.8f * 0.5f);
    EXPECT_EQ(right.baseColor, m.color);
    EXPECT_EQ(right.alpha, 0.8f);
    // A textured material reads its inputs and their derivatives, and its opacity varies.
    EXPECT_TRUE(readsAttributes(m));
    EXPECT_TRUE(readsUvSet(m, 0));
    EXPECT_FALSE(readsUvSet(m, 1));
    EXPECT_EQ(opacityOf(m), Opacity::Varies);
    m.baseColorTexture = {};
    EXPECT_FALSE(readsUvSet(m, 0));
}

// glTF's emissive texture multiplies the emissive factor and nothing else; the
// metallic-roughness texture multiplies roughness by its green channel and metallic by its blue
// (glTF 2.0 "Materials", "Metallic-Roughness Material"), and leaves the colour and alpha alone.
TEST(Material, EmissiveAndMetallicRoughnessTexturesMultiplyTheirFactors) {
    PbrMaterial m;
    m.color = glm::vec3(0.5f);
    m.emissive = {2.0f, 1.0f, 0.5f};
    m.roughness = 0.8f;
    m.metallic = 0.6f;
    m.emissiveTexture = twoTexels();
    m.metallicRoughnessTexture = twoTexels();
    EXPECT_TRUE(readsUvSet(m, 0));
    EXPECT_EQ(opacityOf(m), Opacity::AlwaysOpaque);  // only the base colour's alpha is alpha
    const Surface left = evaluateSurface(m, at(0.25f)), right = evaluateSurface(m, at(0.75f));
    EXPECT_EQ(left.emissive, glm::vec3(2.0f, 0.5f, 0.125f));
    EXPECT_EQ(left.roughness, 0.8f * 0.5f);
    EXPECT_EQ(left.metallic, 0.6f * 0.25f);
    EXPECT_EQ(left.baseColor, m.color);
    EXPECT_EQ(left.alpha, 1.0f);
    EXPECT_EQ(right.emissive, m.emissive);
    EXPECT_EQ(right.roughness, m.roughness);
    EXPECT_EQ(right.metallic, m.metallic);
    // The bound of what it shades covers a roughness taken to 0 by the texture.
    LightSet lights;
    lights.directionals.push_back({glm::vec3(0, 0, -1), glm::vec3(1.0f), 1.0f});
    PbrMaterial smooth = m;
    smooth.metallicRoughnessTexture = {};
    smooth.roughness = 0.0f;
    EXPECT_GE(radianceBound(m, lights), radianceBound(smooth, lights));
}

// A texture whose texCoord is 1 reads the mesh's second set (uv1 and its quad), not the first.
TEST(Material, TextureReadsTheSetItsTexCoordNames) {
    UnlitMaterial m;
    m.baseColorTexture = twoTexels();
    m.baseColorTexture.texCoord = 1;
    EXPECT_FALSE(readsUvSet(m, 0));
    EXPECT_TRUE(readsUvSet(m, 1));
    FragmentInput in = at(0.75f);  // set 0 on the right texel
    in.uv1 = {0.25f, 0.5f};        // set 1 on the left one
    in.uv1Quad = {{in.uv1, in.uv1, in.uv1, in.uv1}};
    EXPECT_EQ(evaluateSurface(m, in).alpha, 0.5f);
}

// Alpha testing per fragment (glTF MASK): below the cutoff discarded, at or above it opaque;
// Opaque ignores every alpha (glTF OPAQUE), and never discards.
TEST(Material, AlphaModesDecidePerFragment) {
    LambertMaterial m;
    m.baseColorTexture = twoTexels();
    m.alphaMode = AlphaMode::Mask;
    m.alphaCutoff = 0.6f;
    const LightSet none;
    EXPECT_TRUE(shade(m, at(0.25f), none, glm::vec3(0, 0, 1)).discarded);  // 0.5 < 0.6
    const ShadedFragment passes = shade(m, at(0.75f), none, glm::vec3(0, 0, 1));
    EXPECT_FALSE(passes.discarded);
    EXPECT_EQ(passes.alpha, 1.0f);
    m.alphaCutoff = 0.5f;  // at the cutoff: kept, and opaque
    EXPECT_EQ(shade(m, at(0.25f), none, glm::vec3(0, 0, 1)).alpha, 1.0f);
    EXPECT_EQ(opacityOf(m), Opacity::Varies);
    m.alphaMode = AlphaMode::Opaque;
    m.alphaCutoff = 0.9f;
    m.alpha.value = 0.1f;
    const ShadedFragment opaque = shade(m, at(0.25f), none, glm::vec3(0, 0, 1));
    EXPECT_FALSE(opaque.discarded);
    EXPECT_EQ(opaque.alpha, 1.0f);
    EXPECT_EQ(opacityOf(m), Opacity::AlwaysOpaque);
    // Untextured, the class follows the constant: Mask at or above the cutoff always opaque.
    UnlitMaterial u;
    u.alphaMode = AlphaMode::Mask;
    u.alphaCutoff = 0.5f;
    u.alpha.value = 0.5f;
    EXPECT_EQ(opacityOf(u), Opacity::AlwaysOpaque);
    u.alpha.value = 0.4f;
    EXPECT_EQ(opacityOf(u), Opacity::NeverOpaque);
    EXPECT_TRUE(shade(u, facingUp(), none, glm::vec3(0, 0, 1)).discarded);
}

// The sample takes the quad's coarse derivatives, the same for its four lanes: here the top
// row spans one texel of a 4x4 texture's level 0 (dFdx), the left column a quarter texel
// (dFdy), and the bottom row spans four texels, so that fine derivatives would minify the
// bottom lanes two levels further, to the 1x1 level's mean.
TEST(Material, TexturesSampleWithTheQuadsCoarseDerivatives) {
    UnlitMaterial m;
    std::vector<float> texels;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const float v = (i + j) % 2 ? 1.0f : 0.0f;
            texels.insert(texels.end(), {v, v, v, 1.0f});
        }
    m.baseColorTexture.texture =
        std::make_shared<const Texture>(Texture::fromFloats(4, 4, texels, true));
    m.baseColorTexture.sampler.magFilter = TexelFilter::Nearest;
    m.baseColorTexture.sampler.minFilter = TexelFilter::Nearest;
    m.baseColorTexture.sampler.mipmapMode = MipmapMode::Nearest;
    FragmentInput in = facingUp();
    in.uvQuad.lane = {glm::vec2(0.125f, 0.125f), glm::vec2(0.375f, 0.125f),
                      glm::vec2(0.125f, 0.1875f), glm::vec2(1.125f, 0.1875f)};
    // Level 0 (lambda = log2(1) = 0: magnified, nearest) at each lane's own coordinates.
    const TextureSlot& t = m.baseColorTexture;
    for (const glm::ivec2 pixel :
         {glm::ivec2(0, 0), glm::ivec2(1, 0), glm::ivec2(0, 1), glm::ivec2(1, 1)}) {
        in.pixel = pixel;
        in.uv = in.uvQuad.lane[std::size_t(quadLane(pixel))];
        const glm::vec4 level0 = t.texture->texel(0, int(in.uv.x * 4) % 4, int(in.uv.y * 4) % 4);
        EXPECT_EQ(evaluateSurface(m, in).baseColor, glm::vec3(level0)) << pixel.x << "," << pixel.y;
    }
    // The fine derivative of the bottom row would read the last level (mean 0.5).
    EXPECT_EQ(sampleLod(*t.texture, t.sampler,
                        in.uvQuad.dFdx(kBottomRight, DerivativePrecision::Fine),
                        in.uvQuad.dFdy(kBottomRight, DerivativePrecision::Fine)),
              2.0f);
}

// The promise kMayBeUniform makes, for every model of the Material variant: a model that does
// not make it always reads attributes (so the A-buffer stores its surface), and one that makes
// it gives, with a constant alpha, the same surface at any fragment input and the same
// radiance at any position under any lights (so the resolve may evaluate it again from the
// material alone).
template <std::size_t I = 0> void checkUniformPromise() {
    if constexpr (I < std::variant_size_v<Material>) {
        using M = std::variant_alternative_t<I, Material>;
        M m;
        m.alpha.value = 0.5f;
        if constexpr (!M::kMayBeUniform) {
            EXPECT_TRUE(readsAttributes(m)) << I;
        } else {
            EXPECT_FALSE(readsAttributes(m)) << I;
            FragmentInput a, b = facingUp();
            b.worldPosition = {3, -2, 7};
            b.viewDepth = 40.0f;
            b.pixel = {17, 3};
            const Surface sa = evaluateSurface(m, a), sb = evaluateSurface(m, b);
            EXPECT_EQ(sa.baseColor, sb.baseColor);
            EXPECT_EQ(sa.alpha, sb.alpha);
            EXPECT_EQ(sa.normal, sb.normal);
            LightSet bright;
            bright.ambient = glm::vec3(2.0f);
            bright.points.push_back({glm::vec3(0, 1, 0), glm::vec3(1.0f), 5.0f});
            EXPECT_EQ(evaluateLighting(m, sa, glm::vec3(0.0f), LightSet{}, glm::vec3(0.0f)),
                      evaluateLighting(m, sa, b.worldPosition, bright, glm::vec3(1, 2, 3)))
                << I;
        }
        checkUniformPromise<I + 1>();
    }
}

TEST(Material, OnlyAModelThatPromisesItHasUniformSurfaces) {
    checkUniformPromise();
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

// Seed 000 Fig. 4: alpha times clamp(lens distance / radius) times smoothstep(depth / fade).
TEST(AlphaProgram, LensDepthFadeFadesInsideTheLensAndNearTheCamera) {
    AlphaProgram a;
    a.kind = AlphaProgram::Kind::LensDepthFade;
    a.value = 0.8f;
    a.lensCenter = {50.5f, 40.5f};
    a.lensRadius = 10.0f;
    a.fadeDistance = 2.0f;
    FragmentInput in;
    in.viewDepth = 5.0f;
    in.pixel = {50, 40};
    EXPECT_EQ(a.evaluate(in), 0.0f) << "the lens's centre is see-through";
    in.pixel = {55, 40};
    EXPECT_NEAR(a.evaluate(in), 0.8f * 0.5f, 1e-6f);
    in.pixel = {80, 40};
    EXPECT_NEAR(a.evaluate(in), 0.8f, 1e-6f);
    in.viewDepth = 0.5f;  // t = 0.25: smoothstep 0.15625
    EXPECT_NEAR(a.evaluate(in), 0.8f * 0.15625f, 1e-6f);
    a.lensRadius = 0.0f;
    a.fadeDistance = 0.0f;
    EXPECT_EQ(a.evaluate(in), 0.8f) << "zero radius and distance leave their factors out";
}

TEST(AlphaProgram, FresnelTurnsOpaqueAtGrazingAngles) {
    AlphaProgram a;
    a.kind = AlphaProgram::Kind::Fresnel;
    a.value = 0.2f;
    FragmentInput in;
    in.worldPosition = glm::vec3(0.0f);
    in.normal = glm::vec3(0.0f, 0.0f, 3.0f);
    in.eye = glm::vec3(0.0f, 0.0f, 4.0f);
    EXPECT_NEAR(a.evaluate(in), 0.2f, 1e-6f) << "normal incidence: the base value";
    in.eye = glm::vec3(4.0f, 0.0f, 4.0f);  // 45 degrees: (1 - cos)^5 = 0.00215
    const float m = 1.0f - std::sqrt(0.5f);
    EXPECT_NEAR(a.evaluate(in), 0.2f + 0.8f * std::pow(m, 5.0f), 1e-6f);
    in.eye = glm::vec3(4.0f, 0.0f, 0.0f);
    EXPECT_NEAR(a.evaluate(in), 1.0f, 1e-6f) << "grazing";
    in.normal = -in.normal;
    in.eye = glm::vec3(0.0f, 0.0f, 4.0f);
    EXPECT_NEAR(a.evaluate(in), 0.2f, 1e-6f) << "either side of the surface";
}

TEST(AlphaProgram, WorldBoxIsTransparentInsideOnly) {
    AlphaProgram a;
    a.kind = AlphaProgram::Kind::WorldBox;
    a.boxMin = {-1.0f, 0.0f, 0.0f};
    a.boxMax = {1.0f, 2.0f, 3.0f};
    a.value = 0.25f;
    a.outsideAlpha = 1.0f;
    FragmentInput in;
    in.worldPosition = {0.5f, 1.0f, 3.0f};  // on the face: inside
    EXPECT_EQ(a.evaluate(in), 0.25f);
    in.worldPosition = {0.5f, -0.01f, 1.0f};
    EXPECT_EQ(a.evaluate(in), 1.0f);
    EXPECT_FALSE(a.isConstant());
}

TEST(SpotLight, FullInsideTheInnerConeZeroOutsideTheOuter) {
    SpotLight s;
    s.position = glm::vec3(0.0f, 0.0f, 1.0f);
    s.direction = glm::vec3(0.0f, 0.0f, -1.0f);
    s.intensity = 1.0f;
    s.cosInner = std::cos(glm::radians(20.0f));
    s.cosOuter = std::cos(glm::radians(40.0f));
    const auto at = [&](float degrees) {
        const glm::vec3 p(std::tan(glm::radians(degrees)), 0.0f, 0.0f);
        return lighting::sampleLight(s, p).radiance.x * glm::dot(s.position - p, s.position - p);
    };
    EXPECT_NEAR(at(0.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(at(15.0f), 1.0f, 1e-6f);
    const float t = (std::cos(glm::radians(30.0f)) - s.cosOuter) / (s.cosInner - s.cosOuter);
    EXPECT_NEAR(at(30.0f), t * t, 1e-5f);
    EXPECT_EQ(at(45.0f), 0.0f);
}

// The windowed falloff reaches exactly zero at the range, so culling by it changes nothing.
TEST(PointLight, RadianceIsExactlyZeroFromItsRangeOn) {
    const PointLight l{glm::vec3(0.0f), glm::vec3(1.0f), 5.0f, 2.0f};
    EXPECT_GT(lighting::sampleLight(l, glm::vec3(1.999f, 0.0f, 0.0f)).radiance.x, 0.0f);
    EXPECT_EQ(lighting::sampleLight(l, glm::vec3(2.0f, 0.0f, 0.0f)).radiance.x, 0.0f);
    EXPECT_EQ(lighting::sampleLight(l, glm::vec3(0.0f, 3.0f, 0.0f)).radiance.x, 0.0f);
}

// Karis 2013 at normal incidence (n = l = v = h): D = 1 / (pi alpha^2), G = 1, F = F0, so the
// radiance under a light of irradiance E is (base (1 - metallic) / pi + F0 / (4 pi alpha^2)) E.
TEST(Pbr, NormalIncidenceMatchesTheClosedForm) {
    for (const auto& [roughness, metallic] : {std::pair{0.5f, 0.0f}, {0.3f, 1.0f}, {0.8f, 0.4f}}) {
        PbrMaterial m;
        m.color = glm::vec3(0.8f, 0.4f, 0.2f);
        m.roughness = roughness;
        m.metallic = metallic;
        const ShadedFragment f =
            shade(m, facingUp(), pointLight({0, 0, 1}, 1.0f), glm::vec3(0, 0, 5));
        const double alpha = double(roughness) * roughness;
        for (int c = 0; c < 3; ++c) {
            const double base = m.color[c];
            const double f0 = 0.04 + (base - 0.04) * metallic;
            const double expected =
                base * (1.0 - metallic) / M_PI + f0 / (4.0 * M_PI * alpha * alpha);
            EXPECT_NEAR(f.color[c], expected, 1e-5 * expected)
                << "roughness " << roughness << ", metallic " << metallic << ", channel " << c;
        }
    }
}

// Off the normal: with a black base colour (no diffuse, F0 = 0.04) the radiance is the
// specular lobe alone, D G F / (4 n.l n.v) n.l, here computed in double from Karis 2013's GGX
// distribution, Smith-Schlick geometry term and Schlick Fresnel.
TEST(Pbr, SpecularLobeFollowsGgxOffTheNormal) {
    PbrMaterial m;
    m.color = glm::vec3(0.0f);  // no diffuse: the specular lobe alone, F0 = 0.04
    m.roughness = 0.4f;
    const glm::vec3 eye(0, 0, 5);
    for (const float degrees : {10.0f, 25.0f, 50.0f}) {
        const float th = glm::radians(degrees);
        const glm::vec3 l(std::sin(th), 0.0f, std::cos(th));
        LightSet lights;
        lights.directionals.push_back({-l, glm::vec3(1.0f), 1.0f});
        const ShadedFragment f = shade(m, facingUp(), lights, eye);
        const double nl = std::cos(double(th)), nv = 1.0;
        const glm::dvec3 h = glm::normalize(glm::dvec3(l) + glm::dvec3(0, 0, 1));
        const double nh = h.z, vh = h.z;
        const double a = 0.16, a2 = a * a, k = 1.4 * 1.4 / 8.0;
        const double d = a2 / (M_PI * std::pow(nh * nh * (a2 - 1.0) + 1.0, 2.0));
        const double g = (nl / (nl * (1 - k) + k)) * (nv / (nv * (1 - k) + k));
        const double fr = 0.04 + 0.96 * std::pow(1.0 - vh, 5.0);
        const double expected = d * g * fr / (4.0 * nl * nv) * nl;
        // Float against double: near the lobe's peak q = n.h^2 (a^2 - 1) + 1 cancels to ~0.03,
        // which leaves the float result ~1e-5 off; a wrong term would be off by percents.
        EXPECT_NEAR(f.color.r, expected, 1e-4 * expected) << degrees << " degrees";
    }
}

// radianceBound (material.h) holds for every fragment: random materials of each model under
// random lights, at random points (some a hair from a point light, where the inverse square
// is clamped), facing random ways, seen from random eyes; and it is reached, up to rounding, by
// a Lambert surface touching a point light it faces, so that it is not vacuous.
TEST(RadianceBound, HoldsForEveryFragmentAndIsReached) {
    std::mt19937 rng(0xb0a2d);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const auto vec = [&](float scale) {
        return glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f) * scale;
    };
    const auto unit = [&] {
        glm::vec3 v;
        do v = vec(2.0f);
        while (glm::length(v) < 0.1f);
        return glm::normalize(v);
    };
    const auto colour = [&] {
        return glm::vec3(u(rng), u(rng), u(rng)) * (u(rng) < 0.2f ? 40.0f : 1.5f);
    };
    std::array<double, std::variant_size_v<Material>> worstRatio{};
    for (int trial = 0; trial < 4000; ++trial) {
        LightSet lights;
        lights.ambient = colour() * 0.1f;
        const glm::vec3 p = vec(4.0f);
        for (int k = int(rng() % 4); k > 0; --k) {
            const glm::vec3 at = u(rng) < 0.3f ? p + unit() * 1e-5f : vec(6.0f);
            lights.points.push_back({at, colour(), u(rng) * 100.0f, u(rng) < 0.5f ? 0.0f : 5.0f});
        }
        for (int k = int(rng() % 3); k > 0; --k)
            lights.spots.push_back({p + unit() * (u(rng) < 0.3f ? 1e-5f : 2.0f), unit(), colour(),
                                    u(rng) * 100.0f, 0.0f, 0.9f, 0.5f});
        for (int k = int(rng() % 3); k > 0; --k)
            lights.directionals.push_back({unit(), colour(), u(rng) * 10.0f});
        Surface s;
        s.baseColor = colour();
        s.emissive = u(rng) < 0.5f ? colour() : glm::vec3(0.0f);
        s.normal = unit();
        s.roughness = u(rng) < 0.2f ? 0.0f : u(rng);
        s.metallic = u(rng);
        const glm::vec3 eye = p + unit() * (0.01f + 5.0f * u(rng));
        const auto check = [&](const auto& m) {
            const Material material = m;
            const double bound = radianceBound(material, lights);
            const glm::vec3 c = evaluateLighting(m, s, p, lights, eye);
            // How much of the lights' share of the bound the lights' share of the radiance
            // reaches (the emissive and ambient terms are exact).
            LightSet unlit;
            unlit.ambient = lights.ambient;
            const double fixed = radianceBound(material, unlit);
            for (int k = 0; k < 3; ++k) {
                EXPECT_LE(double(c[k]), bound * (1.0 + 1e-5)) << "trial " << trial;
                const glm::vec3 base = evaluateLighting(m, s, p, unlit, eye);
                if (bound > fixed) {
                    double& worst = worstRatio[material.index()];
                    worst = std::max(worst, (double(c[k]) - base[k]) / (bound - fixed));
                }
            }
        };
        UnlitMaterial unlit;
        unlit.color = s.baseColor;
        unlit.emissive = s.emissive;
        check(unlit);
        LambertMaterial lambert;
        lambert.color = s.baseColor;
        lambert.emissive = s.emissive;
        check(lambert);
        BlinnPhongMaterial phong;
        phong.color = s.baseColor;
        phong.emissive = s.emissive;
        phong.specular = colour();
        phong.shininess = u(rng) * 200.0f;
        check(phong);
        PbrMaterial pbr;
        pbr.color = s.baseColor;
        pbr.emissive = s.emissive;
        pbr.roughness = s.roughness;
        pbr.metallic = s.metallic;
        check(pbr);
    }
    std::printf("[ measured ] radiance bound: the lights' radiance reaches at most %.3g (Lambert), "
                "%.3g (Blinn-Phong), %.3g (PBR) of their share of the bound\n",
                worstRatio[1], worstRatio[2], worstRatio[3]);
    LambertMaterial m;
    m.color = glm::vec3(0.5f, 1.0f, 0.25f);
    Surface s;
    s.baseColor = m.color;
    // At 1e-4, where the squared distance meets its clamp and the direction is still unit.
    const LightSet touching = pointLight(glm::vec3(0.0f, 0.0f, 1e-4f), 3.0f);
    const glm::vec3 c = evaluateLighting(m, s, glm::vec3(0.0f), touching, glm::vec3(0, 0, 5));
    EXPECT_NEAR(double(c.g) / radianceBound(m, touching), 1.0, 1e-5);
}

}  // namespace
}  // namespace oitref
