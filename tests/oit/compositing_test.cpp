// The compositing operators against closed forms.
#include "oit/compositing.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace oitref::compositing {
namespace {

using glm::vec4;

void expectNear(const vec4& a, const vec4& b, float tol) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[k], b[k], tol) << "channel " << k;
}

std::vector<vec4> randomLayers(std::mt19937& rng, int n) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<vec4> layers;
    for (int i = 0; i < n; ++i) layers.push_back(premultiply({u(rng), u(rng), u(rng), u(rng)}));
    return layers;
}

TEST(Compositing, NLayersOfAlphaGiveCoverageOneMinusOneMinusAlphaToTheN) {
    for (const float a : {0.1f, 0.5f, 0.9f})
        for (const int n : {1, 2, 7, 32}) {
            const std::vector<vec4> layers(n, premultiply({1.0f, 0.5f, 0.25f, a}));
            const vec4 c = compositeFrontToBack(layers);
            const float coverage = 1.0f - std::pow(1.0f - a, float(n));
            EXPECT_NEAR(c.a, coverage, 1e-6f) << "a=" << a << " n=" << n;
            // All layers share one hue, so the composite is that hue times the coverage.
            expectNear(c, vec4(1.0f, 0.5f, 0.25f, 1.0f) * coverage, 1e-6f);
        }
}

TEST(Compositing, OverIsAssociative) {
    std::mt19937 rng(1);
    for (int i = 0; i < 1000; ++i) {
        const auto l = randomLayers(rng, 3);
        expectNear(over(over(l[0], l[1]), l[2]), over(l[0], over(l[1], l[2])), 1e-6f);
    }
}

TEST(Compositing, FrontToBackEqualsBackToFront) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (int i = 0; i < 200; ++i) {
        const auto layers = randomLayers(rng, 1 + i % 40);
        const vec4 bg = premultiply({u(rng), u(rng), u(rng), 1.0f});
        expectNear(compositeFrontToBack(layers, bg), compositeBackToFront(layers, bg), 2e-6f);
    }
}

TEST(Compositing, OverOfOpaqueFrontHidesBack) {
    const vec4 front(0.2f, 0.3f, 0.4f, 1.0f);
    EXPECT_EQ(over(front, vec4(0.9f, 0.9f, 0.9f, 1.0f)), front);
}

TEST(Compositing, PremultiplyRoundTrips) {
    const vec4 straight(0.25f, 0.5f, 0.75f, 0.5f);
    EXPECT_EQ(premultiply(straight), vec4(0.125f, 0.25f, 0.375f, 0.5f));
    EXPECT_EQ(unpremultiply(premultiply(straight)), straight);
    EXPECT_EQ(unpremultiply(vec4(0.0f)), vec4(0.0f)) << "zero alpha has no hue";
}

TEST(Compositing, AdditiveSumsColourAndAccumulatesCoverage) {
    // Colour adds unweighted by alpha; coverage is 1 - (1 - 0.5)(1 - 0.25).
    const vec4 r = additive(vec4(0.25f, 0.5f, 0.0f, 0.5f), vec4(0.25f, 0.25f, 0.5f, 0.25f));
    EXPECT_EQ(r, vec4(0.5f, 0.75f, 0.5f, 0.625f));
    EXPECT_EQ(additive(vec4(0.75f, 0.0f, 0.0f, 0.0f), vec4(0.5f, 0.0f, 0.0f, 0.0f)).r, 1.0f)
        << "saturates at 1";
    // Order does not matter, saturation included.
    const vec4 a(0.6f, 0.1f, 0.3f, 0.5f), b(0.7f, 0.2f, 0.1f, 0.5f), c(0.1f, 0.9f, 0.2f, 0.5f);
    expectNear(additive(additive(additive(vec4(0.0f), a), b), c),
               additive(additive(additive(vec4(0.0f), c), a), b), 1e-7f);
}

TEST(Compositing, MultiplicativeFiltersColourAndKeepsCoverage) {
    const vec4 white(1.0f), a(0.5f, 0.25f, 1.0f, 0.5f), b(0.5f, 1.0f, 0.0f, 0.3f);
    EXPECT_EQ(multiplicative(white, a), vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(multiplicative(multiplicative(white, a), b),
              multiplicative(multiplicative(white, b), a));
    const vec4 black(0.0f, 0.0f, 0.0f, 1.0f);
    EXPECT_EQ(multiplicative(black, a), black) << "black stays black";
    const vec4 r = multiplicative(vec4(0.2f, 0.4f, 0.6f, 0.8f), a);
    EXPECT_LE(r.r, r.a);
    EXPECT_LE(r.b, r.a) << "stays valid premultiplied colour";
}

}  // namespace
}  // namespace oitref::compositing
