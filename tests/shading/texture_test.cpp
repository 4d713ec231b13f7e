// Textures and samplers (shading/texture.h) against an oracle written here from the Vulkan
// specification's "Image Operations" chapter, sharing no code with it: texel conversion per
// texel in double, the level sizes, the box-filtered chain, wrapping by periodic reflection,
// the LOD in double, and filtering with double weights; 20,000 random samples over formats,
// sizes (non-powers of two, 1-texel), samplers, coordinates on texel centres and edges, far
// outside [0, 1], and derivatives from magnified to past the last level.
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

// --- the oracle ---------------------------------------------------------------------------

double decodeSrgb(int code) {
    const double c = code / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// A level as the oracle keeps it: decoded RGBA in double.
struct OracleLevel {
    int w = 0, h = 0;
    std::vector<glm::dvec4> texels;
    glm::dvec4 at(int i, int j) const {
        return texels[std::size_t(j) * std::size_t(w) + std::size_t(i)];
    }
};

std::vector<OracleLevel> oracleLevels(const Texture& t) {
    std::vector<OracleLevel> levels;
    for (int l = 0; l < t.levels(); ++l) {
        OracleLevel o{t.width(l), t.height(l), {}};
        for (int j = 0; j < o.h; ++j)
            for (int i = 0; i < o.w; ++i) o.texels.push_back(glm::dvec4(t.texel(l, i, j)));
        levels.push_back(std::move(o));
    }
    return levels;
}

// Wrapping by periodic reflection: the integer coordinate reduced into one period.
int oracleWrap(double i, int size, WrapMode mode) {
    if (mode == WrapMode::ClampToEdge) return int(std::min(std::max(i, 0.0), double(size - 1)));
    if (mode == WrapMode::Repeat) return int(i - double(size) * std::floor(i / double(size)));
    const double period = 2.0 * size;
    const double t = i - period * std::floor(i / period);  // in [0, 2 size)
    return int(t < size ? t : period - 1.0 - t);
}

glm::dvec4 oracleFilter(const OracleLevel& l, const Sampler& s, glm::vec2 st, TexelFilter f) {
    // u as the shader's float arithmetic gives it, so that both pick the same texels.
    const float u = st.x * float(l.w), v = st.y * float(l.h);
    if (f == TexelFilter::Nearest)
        return l.at(oracleWrap(std::floor(double(u)), l.w, s.wrapU),
                    oracleWrap(std::floor(double(v)), l.h, s.wrapV));
    const double x = double(u - 0.5f), y = double(v - 0.5f);
    const double i0 = std::floor(x), j0 = std::floor(y), a = x - i0, b = y - j0;
    glm::dvec4 sum(0.0);
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
            const double weight = (di ? a : 1.0 - a) * (dj ? b : 1.0 - b);
            sum +=
                weight * l.at(oracleWrap(i0 + di, l.w, s.wrapU), oracleWrap(j0 + dj, l.h, s.wrapV));
        }
    return sum;
}

double oracleLod(const OracleLevel& base, const Sampler& s, glm::vec2 dx, glm::vec2 dy) {
    const double rx = std::hypot(double(dx.x) * base.w, double(dx.y) * base.h);
    const double ry = std::hypot(double(dy.x) * base.w, double(dy.y) * base.h);
    const double bias = std::min(std::max(double(s.lodBias), -2.0), 2.0);
    return std::min(std::max(std::log2(std::max(rx, ry)) + bias, double(s.minLod)),
                    double(s.maxLod));
}

// `skip` set where lambda lies so close to a decision (magnification at 0, a nearest level's
// rounding at k + 0.5) that float and double may decide differently.
glm::dvec4 oracleSample(const std::vector<OracleLevel>& levels, const Sampler& s, glm::vec2 st,
                        double lambda, bool& skip) {
    const double q = double(levels.size() - 1);
    // A lambda clamped to minLod or maxLod is the same value in float and double.
    const bool clamped = lambda == double(s.minLod) || lambda == double(s.maxLod);
    skip = !clamped && std::abs(lambda) < 1e-4;
    if (lambda <= 0.0) return oracleFilter(levels[0], s, st, s.magFilter);
    const double d = std::min(lambda, q);
    if (s.mipmapMode == MipmapMode::Nearest) {
        const double rounded = std::ceil(d + 0.5) - 1.0;
        skip = skip || (!clamped && d < q && std::abs(d + 0.5 - std::round(d + 0.5)) < 1e-4);
        return oracleFilter(levels[std::size_t(rounded)], s, st, s.minFilter);
    }
    const double hi = std::floor(d), delta = d - hi;
    const std::size_t lo = std::size_t(std::min(hi + 1.0, q));
    return (1.0 - delta) * oracleFilter(levels[std::size_t(hi)], s, st, s.minFilter) +
           delta * oracleFilter(levels[lo], s, st, s.minFilter);
}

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
