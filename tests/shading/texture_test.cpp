// Textures and samplers (shading/texture.h) against the oracle written from the Vulkan
// specification's (tests/support/texture_oracle.h) "Image Operations" chapter, sharing no code with
// it: texel conversion per texel in double, the level sizes, the box-filtered chain, wrapping by
// periodic reflection, the LOD in double, and filtering with double weights; 20,000 random samples
// over formats, sizes (non-powers of two, 1-texel), samplers, coordinates on texel centres and
// edges, far outside [0, 1], and derivatives from magnified to past the last level.
#include "tests/support/texture_oracle.h"

#include "shading/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <random>
#include <stdexcept>
#include <vector>

namespace oitref {
namespace {

using test::decodeSrgb;
using test::OracleLevel;
using test::oracleLevels;
using test::oracleLod;
using test::oracleSample;

// --- the tests -----------------------------------------------------------------------------

TEST(Texture, EightBitCodesConvertAsTheSpecificationSays) {
    for (int c = 0; c < 256; ++c) {
        EXPECT_EQ(decodeUnorm8(std::uint8_t(c)), float(c / 255.0)) << c;
        EXPECT_EQ(decodeSrgb8(std::uint8_t(c)), float(decodeSrgb(c))) << c;
        // Encoding the decoded value gives the code back.
        EXPECT_EQ(encodeSrgb8(decodeSrgb(c)), c) << c;
        EXPECT_EQ(encodeUnorm8(c / 255.0), c) << c;
    }
    EXPECT_EQ(decodeSrgb8(0), 0.0f);
    EXPECT_EQ(decodeSrgb8(255), 1.0f);
    EXPECT_NEAR(decodeSrgb8(188), 0.5029, 1e-4);  // the code nearest to linear 0.5
    EXPECT_EQ(encodeUnorm8(NAN), 0);
    EXPECT_EQ(encodeUnorm8(-1.0), 0);
    EXPECT_EQ(encodeUnorm8(INFINITY), 255);
    EXPECT_EQ(encodeSrgb8(NAN), 0);
}

TEST(Texture, MipLevelsHalveDownToOneTexel) {
    EXPECT_EQ(fullMipLevels(1, 1), 1);
    EXPECT_EQ(fullMipLevels(256, 1), 9);
    EXPECT_EQ(fullMipLevels(5, 3), 3);
    const Texture t = Texture::fromCodes(5, 3, TexelFormat::Unorm8,
                                         std::vector<std::uint8_t>(5 * 3 * 4, 7), true);
    ASSERT_EQ(t.levels(), 3);
    EXPECT_EQ(t.width(1), 2);
    EXPECT_EQ(t.height(1), 1);
    EXPECT_EQ(t.width(2), 1);
    EXPECT_EQ(t.height(2), 1);
    EXPECT_EQ(t.bytes(), (15 + 2 + 1) * 4u);
    EXPECT_THROW(Texture::fromCodes(2, 2, TexelFormat::Unorm8, std::vector<std::uint8_t>(15), true),
                 std::invalid_argument);
    EXPECT_THROW(Texture::fromCodes(0, 2, TexelFormat::Unorm8, {}, true), std::invalid_argument);
}

// Every texel of level l + 1 is the mean of its 2x2 texels of level l (clamped to its size) in
// linear values, stored as the nearest code of the format.
TEST(Texture, TheBoxFilterAveragesLinearValues) {
    std::mt19937 rng(7);
    for (const TexelFormat format : {TexelFormat::Unorm8, TexelFormat::Srgb8}) {
        for (const auto& [w, h] : {std::pair{7, 5}, std::pair{16, 16}, std::pair{1, 9}}) {
            std::vector<std::uint8_t> codes(std::size_t(w * h * 4));
            for (std::uint8_t& c : codes) c = std::uint8_t(rng() % 256);
            const Texture t = Texture::fromCodes(w, h, format, codes, true);
            for (int l = 0; l + 1 < t.levels(); ++l)
                for (int j = 0; j < t.height(l + 1); ++j)
                    for (int i = 0; i < t.width(l + 1); ++i)
                        for (int c = 0; c < 4; ++c) {
                            double mean = 0.0;
                            for (int dj = 0; dj < 2; ++dj)
                                for (int di = 0; di < 2; ++di)
                                    mean += t.texel(l, std::min(2 * i + di, t.width(l) - 1),
                                                    std::min(2 * j + dj, t.height(l) - 1))[c] /
                                            4.0;
                            const bool srgb = format == TexelFormat::Srgb8 && c < 3;
                            // Within half a code of the mean, in the format's encoding.
                            const double encodedMean =
                                srgb ? (mean <= 0.0031308 ? mean * 12.92
                                                          : 1.055 * std::pow(mean, 1 / 2.4) - 0.055)
                                     : mean;
                            const double got = t.texel(l + 1, i, j)[c];
                            const double encodedGot =
                                srgb ? (got <= 0.0031308 ? got * 12.92
                                                         : 1.055 * std::pow(got, 1 / 2.4) - 0.055)
                                     : got;
                            EXPECT_LE(std::abs(encodedGot - encodedMean), 0.5 / 255 + 1e-6)
                                << w << "x" << h << " level " << l + 1;
                        }
        }
    }
}

TEST(Texture, GltfSamplersMapToVulkansState) {
    const Sampler none = Sampler::fromGltf(0, 0, 0, 0);
    EXPECT_EQ(none.magFilter, TexelFilter::Linear);
    EXPECT_EQ(none.minFilter, TexelFilter::Linear);
    EXPECT_EQ(none.mipmapMode, MipmapMode::Linear);
    EXPECT_EQ(none.wrapU, WrapMode::Repeat);
    const Sampler nearest = Sampler::fromGltf(9728, 9728, 33071, 33648);
    EXPECT_EQ(nearest.minFilter, TexelFilter::Nearest);
    EXPECT_EQ(nearest.maxLod, 0.25f);  // no mipmaps: the Vulkan emulation of GL's
    EXPECT_EQ(nearest.wrapU, WrapMode::ClampToEdge);
    EXPECT_EQ(nearest.wrapV, WrapMode::MirroredRepeat);
    const Sampler lnm = Sampler::fromGltf(9729, 9985, 10497, 10497);
    EXPECT_EQ(lnm.minFilter, TexelFilter::Linear);
    EXPECT_EQ(lnm.mipmapMode, MipmapMode::Nearest);
    const Sampler nml = Sampler::fromGltf(9729, 9986, 10497, 10497);
    EXPECT_EQ(nml.minFilter, TexelFilter::Nearest);
    EXPECT_EQ(nml.mipmapMode, MipmapMode::Linear);
    for (const int bad : {1, 9730, 9983, 9988, -1, 33072})
        EXPECT_THROW(Sampler::fromGltf(bad == 9983 || bad == 9988 ? 9729 : bad,
                                       bad == 9983 || bad == 9988 ? bad : 9729, 10497, 10497),
                     std::invalid_argument)
            << bad;
    EXPECT_THROW(Sampler::fromGltf(9729, 9729, 5, 10497), std::invalid_argument);
    EXPECT_THROW(Sampler::fromGltf(9729, 9729, 10497, 33070), std::invalid_argument);
}

// The sampler against the oracle on random textures, samplers, coordinates and derivatives.
TEST(Texture, SamplingEqualsTheSpecificationsOracle) {
    std::mt19937 rng(33);
    const auto uniform = [&](float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(rng);
    };
    int compared = 0, skipped = 0;
    for (int k = 0; k < 200; ++k) {
        const int w = 1 + int(rng() % 19), h = 1 + int(rng() % 13);
        const TexelFormat format = TexelFormat(rng() % 3);
        Texture t;
        if (format == TexelFormat::Float32) {
            std::vector<float> values(std::size_t(w * h * 4));
            for (float& v : values) v = uniform(-2.0f, 3.0f);
            t = Texture::fromFloats(w, h, values, rng() % 4 != 0);
        } else {
            std::vector<std::uint8_t> codes(std::size_t(w * h * 4));
            for (std::uint8_t& c : codes) c = std::uint8_t(rng() % 256);
            t = Texture::fromCodes(w, h, format, codes, rng() % 4 != 0);
        }
        const std::vector<OracleLevel> levels = oracleLevels(t);
        for (int n = 0; n < 100; ++n) {
            Sampler s;
            s.magFilter = TexelFilter(rng() % 2);
            s.minFilter = TexelFilter(rng() % 2);
            s.mipmapMode = MipmapMode(rng() % 2);
            s.wrapU = WrapMode(rng() % 3);
            s.wrapV = WrapMode(rng() % 3);
            s.lodBias = rng() % 3 == 0 ? uniform(-3.0f, 3.0f) : 0.0f;
            if (rng() % 4 == 0) {
                s.minLod = uniform(0.0f, 2.0f);
                s.maxLod = s.minLod + uniform(0.0f, 3.0f);
            }
            // Coordinates: anywhere, far outside, or on a texel's centre or edge.
            glm::vec2 st{uniform(-3.0f, 4.0f), uniform(-3.0f, 4.0f)};
            if (rng() % 3 == 0)
                st = {(float(int(rng() % 64) - 20) + 0.5f * float(rng() % 2)) / float(w),
                      (float(int(rng() % 64) - 20) + 0.5f * float(rng() % 2)) / float(h)};
            if (rng() % 20 == 0) st *= 1e5f;
            // Derivatives from a fraction of a texel to beyond the whole texture.
            const float scale = std::exp2(uniform(-4.0f, 6.0f)) / float(std::max(w, h));
            const glm::vec2 dx{uniform(-1.0f, 1.0f) * scale, uniform(-1.0f, 1.0f) * scale};
            const glm::vec2 dy{uniform(-1.0f, 1.0f) * scale, uniform(-1.0f, 1.0f) * scale};

            const double lambda = oracleLod(levels[0], s, dx, dy);
            const float got = sampleLod(t, s, dx, dy);
            ASSERT_NEAR(got, lambda, 1e-4 * std::max(1.0, std::abs(lambda)));
            bool skip = false;
            const glm::dvec4 want = oracleSample(levels, s, st, lambda, skip);
            if (skip) {
                ++skipped;
                continue;
            }
            const glm::vec4 sampled = sample(t, s, st, dx, dy);
            ++compared;
            for (int c = 0; c < 4; ++c)
                ASSERT_NEAR(sampled[c], want[c], 2e-5 * std::max(1.0, std::abs(want[c])))
                    << "texture " << w << "x" << h << " format " << int(format) << " st (" << st.x
                    << ", " << st.y << ") lambda " << lambda << " channel " << c;
        }
    }
    std::cout << "[ measured ] sampler against the oracle: " << compared << " samples compared, "
              << skipped << " left out at a level decision float and double may round apart\n";
    EXPECT_GT(compared, 19500);
    EXPECT_LT(skipped, 100);
}

// Zero derivatives take minLod (magnified at the default), NaN ones level 0 magnified; NaN or
// infinite coordinates read texel 0 of the level rather than out of bounds.
TEST(Texture, DegenerateInputStaysInBounds) {
    const Texture t =
        Texture::fromCodes(4, 4, TexelFormat::Unorm8, std::vector<std::uint8_t>(64, 200), true);
    Sampler s;
    EXPECT_EQ(sampleLod(t, s, {0, 0}, {0, 0}), 0.0f);
    s.minLod = 1.0f;
    EXPECT_EQ(sampleLod(t, s, {0, 0}, {0, 0}), 1.0f);
    EXPECT_TRUE(std::isnan(sampleLod(t, s, {NAN, 0}, {0, 0})));
    for (const float bad : {NAN, INFINITY, -INFINITY, 3e38f}) {
        const glm::vec4 c = sample(t, s, {bad, 0.5f}, {bad, 0}, {0, bad});
        EXPECT_EQ(c, glm::vec4(200 / 255.0f)) << bad;
    }
}

}  // namespace
}  // namespace oitref
