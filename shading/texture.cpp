// Texel conversion, mip chains and the sampling steps of the Vulkan specification's "Image
// Operations" chapter (texture.h), each function named after the step it is.
#include "texture.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace oitref {

// The words hold the codes' bytes in memory order, and texel() takes code c as bits 8c.
static_assert(std::endian::native == std::endian::little, "texel words are little-endian");

namespace {

// The 256 conversions of each 8-bit format, computed once in double and rounded to float.
struct CodeTables {
    std::array<float, 256> unorm{}, srgb{};
    CodeTables() {
        for (int c = 0; c < 256; ++c) {
            const double v = c / 255.0;
            unorm[std::size_t(c)] = float(v);
            srgb[std::size_t(c)] =
                float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
        }
    }
};
const CodeTables& tables() {
    static const CodeTables t;
    return t;
}

// The integer texel coordinate of an unnormalized coordinate, kept finite: floor(u) in double,
// within +-2^40 (far past any texture, so that wrapping sees the same texel a float u could
// address), and 0 for NaN or an infinity.
std::int64_t texelIndex(double u) {
    if (!std::isfinite(u)) return 0;
    return std::int64_t(std::clamp(std::floor(u), -0x1p40, 0x1p40));
}

// Vulkan "Wrapping Operation": the texel a coordinate i of a level `size` texels wide reads.
int wrap(std::int64_t i, int size, WrapMode mode) {
    const std::int64_t n = size;
    switch (mode) {
    case WrapMode::Repeat: return int(((i % n) + n) % n);
    case WrapMode::MirroredRepeat: {
        const std::int64_t m = ((i % (2 * n)) + 2 * n) % (2 * n) - n;  // (i mod 2n) - n
        return int((n - 1) - (m >= 0 ? m : -(1 + m)));                 // (n - 1) - mirror(m)
    }
    case WrapMode::ClampToEdge: break;
    }
    return int(std::clamp<std::int64_t>(i, 0, n - 1));
}

// Vulkan "Texel Nearest Filtering" and "Texel Linear Filtering" on one level.
glm::vec4 filterLevel(const Texture& t, const Sampler& s, int level, glm::vec2 st,
                      TexelFilter filter) {
    const int w = t.width(level), h = t.height(level);
    const float u = st.x * float(w), v = st.y * float(h);
    if (filter == TexelFilter::Nearest)
        return t.texel(level, wrap(texelIndex(u), w, s.wrapU), wrap(texelIndex(v), h, s.wrapV));
    const float u0 = u - 0.5f, v0 = v - 0.5f;
    const std::int64_t i0 = texelIndex(u0), j0 = texelIndex(v0);
    // frac(u - 0.5): 0 where the coordinate is not finite (texelIndex gave texel 0).
    const float a = std::isfinite(u0) ? u0 - std::floor(u0) : 0.0f;
    const float b = std::isfinite(v0) ? v0 - std::floor(v0) : 0.0f;
    const int ia = wrap(i0, w, s.wrapU), ib = wrap(i0 + 1, w, s.wrapU);
    const int ja = wrap(j0, h, s.wrapV), jb = wrap(j0 + 1, h, s.wrapV);
    // The specification's weighted sum in its nested-lerp form, which equals it in exact
    // arithmetic and gives equal texels back exactly in float: an opaque texture (alpha 1
    // everywhere) filters to alpha 1, not 1 - 2^-24, and stays opaque.
    const glm::vec4 t00 = t.texel(level, ia, ja), t10 = t.texel(level, ib, ja);
    const glm::vec4 t01 = t.texel(level, ia, jb), t11 = t.texel(level, ib, jb);
    const glm::vec4 top = t00 + a * (t10 - t00), bottom = t01 + a * (t11 - t01);
    return top + b * (bottom - top);
}

}  // namespace

float decodeUnorm8(std::uint8_t code) {
    return tables().unorm[code];
}

float decodeSrgb8(std::uint8_t code) {
    return tables().srgb[code];
}

const float* unorm8Table() {
    return tables().unorm.data();
}

const float* srgb8Table() {
    return tables().srgb.data();
}

std::uint8_t encodeUnorm8(double value) {
    if (!(value > 0.0)) return 0;
    return std::uint8_t(std::lround(std::min(value, 1.0) * 255.0));
}

std::uint8_t encodeSrgb8(double value) {
    if (!(value > 0.0)) return 0;
    const double v = std::min(value, 1.0);
    return encodeUnorm8(v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055);
}

int fullMipLevels(int width, int height) {
    int levels = 1;
    for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
    return levels;
}

Texture Texture::fromCodes(int width, int height, TexelFormat format,
                           std::vector<std::uint8_t> codes, bool mipmaps) {
    if (format == TexelFormat::Float32 || width < 1 || height < 1 ||
        codes.size() != std::size_t(width) * std::size_t(height) * 4)
        throw std::invalid_argument("Texture::fromCodes: not an 8-bit RGBA image of that size");
    Texture t;
    t.format_ = format;
    t.levels_.push_back({width, height, 0});
    t.words_.resize(codes.size() / 4);
    std::memcpy(t.words_.data(), codes.data(), codes.size());
    if (mipmaps) t.buildMipChain();
    return t;
}

Texture Texture::fromFloats(int width, int height, std::vector<float> values, bool mipmaps) {
    if (width < 1 || height < 1 || values.size() != std::size_t(width) * std::size_t(height) * 4)
        throw std::invalid_argument("Texture::fromFloats: not an RGBA image of that size");
    Texture t;
    t.format_ = TexelFormat::Float32;
    t.levels_.push_back({width, height, 0});
    t.values_ = std::move(values);
    if (mipmaps) t.buildMipChain();
    return t;
}

float Texture::largestColor() const {
    float largest = 0.0f;
    for (int j = 0; j < height(0); ++j)
        for (int i = 0; i < width(0); ++i) {
            const glm::vec4 c = texel(0, i, j);
            largest = std::max({largest, c.r, c.g, c.b});
        }
    return largest;
}

// The box filter: texel (i, j) of level l + 1 is the mean of texels (2i + di, 2j + dj), di, dj
// in {0, 1}, of level l, clamped to its size (a 1-texel dimension averages its one texel
// twice; an odd one leaves its last texel out, as a 2x2 box does), in linear values (sRGB
// decoded first) and double, then stored in the texture's format, the 8-bit ones rounded to the
// nearest code. GPUs' vkCmdBlitImage and glGenerateMipmap filters are the implementation's
// choice; a user comparing against an engine with its own chain gives the texture its levels.
void Texture::buildMipChain() {
    const int count = fullMipLevels(levels_[0].width, levels_[0].height);
    while (levels() < count) {
        const int l = levels() - 1;
        const int w = std::max(1, width(l) / 2), h = std::max(1, height(l) / 2);
        const Level next{w, h, texels()};
        std::vector<std::uint8_t> codes;
        std::vector<float> values;
        (format_ == TexelFormat::Float32 ? values.resize(std::size_t(w) * h * 4)
                                         : codes.resize(std::size_t(w) * h * 4));
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i) {
                glm::dvec4 sum(0.0);
                for (int dj = 0; dj < 2; ++dj)
                    for (int di = 0; di < 2; ++di)
                        sum += glm::dvec4(texel(l, std::min(2 * i + di, width(l) - 1),
                                                std::min(2 * j + dj, height(l) - 1)));
                const glm::dvec4 mean = sum / 4.0;
                const std::size_t o = (std::size_t(j) * std::size_t(w) + std::size_t(i)) * 4;
                for (int c = 0; c < 4; ++c) {
                    if (format_ == TexelFormat::Float32)
                        values[o + std::size_t(c)] = float(mean[c]);
                    else
                        codes[o + std::size_t(c)] = format_ == TexelFormat::Srgb8 && c < 3
                                                        ? encodeSrgb8(mean[c])
                                                        : encodeUnorm8(mean[c]);
                }
            }
        levels_.push_back(next);
        values_.insert(values_.end(), values.begin(), values.end());
        const std::size_t at = words_.size();
        words_.resize(at + codes.size() / 4);
        if (!codes.empty()) std::memcpy(words_.data() + at, codes.data(), codes.size());
    }
}

glm::vec4 Texture::texel(int level, int i, int j) const {
    const Level& l = levels_[std::size_t(level)];
    const std::size_t k = l.start + std::size_t(j) * std::size_t(l.width) + std::size_t(i);
    if (format_ == TexelFormat::Float32)
        return {values_[4 * k], values_[4 * k + 1], values_[4 * k + 2], values_[4 * k + 3]};
    const std::uint32_t w = words_[k];
    const auto code = [&](int c) { return std::uint8_t(w >> (8 * c)); };
    if (format_ == TexelFormat::Srgb8)
        return {decodeSrgb8(code(0)), decodeSrgb8(code(1)), decodeSrgb8(code(2)),
                decodeUnorm8(code(3))};
    return {decodeUnorm8(code(0)), decodeUnorm8(code(1)), decodeUnorm8(code(2)),
            decodeUnorm8(code(3))};
}

std::span<const std::uint8_t> Texture::codes(int level) const {
    if (format_ == TexelFormat::Float32) return {};
    const Level& l = levels_[std::size_t(level)];
    return {reinterpret_cast<const std::uint8_t*>(words_.data() + l.start),
            std::size_t(l.width) * std::size_t(l.height) * 4};
}

std::size_t Texture::texels() const {
    const Level& l = levels_.back();
    return l.start + std::size_t(l.width) * std::size_t(l.height);
}

std::size_t Texture::bytes() const {
    return words_.size() * sizeof(std::uint32_t) + values_.size() * sizeof(float);
}

std::string_view filterName(TexelFilter f) {
    return f == TexelFilter::Nearest ? "nearest" : "linear";
}

std::string_view mipmapModeName(MipmapMode m) {
    return m == MipmapMode::Nearest ? "nearest" : "linear";
}

std::string_view wrapModeName(WrapMode w) {
    switch (w) {
    case WrapMode::Repeat: return "repeat";
    case WrapMode::MirroredRepeat: return "mirrored-repeat";
    case WrapMode::ClampToEdge: break;
    }
    return "clamp-to-edge";
}

Sampler Sampler::fromGltf(int magFilter, int minFilter, int wrapS, int wrapT) {
    Sampler s;
    switch (magFilter) {
    case 0:
    case 9729: s.magFilter = TexelFilter::Linear; break;
    case 9728: s.magFilter = TexelFilter::Nearest; break;
    default:
        throw std::invalid_argument("magFilter " + std::to_string(magFilter) +
                                    ": glTF defines 9728 (NEAREST) and 9729 (LINEAR)");
    }
    switch (minFilter) {
    case 9728:
    case 9729:  // no mipmaps: level 0 only (Vulkan's maxLod 0.25 emulation)
        s.minFilter = minFilter == 9728 ? TexelFilter::Nearest : TexelFilter::Linear;
        s.mipmapMode = MipmapMode::Nearest;
        s.maxLod = 0.25f;
        break;
    case 9984:
    case 9985:
    case 9986:
    case 9987:
        s.minFilter =
            minFilter == 9984 || minFilter == 9986 ? TexelFilter::Nearest : TexelFilter::Linear;
        s.mipmapMode = minFilter <= 9985 ? MipmapMode::Nearest : MipmapMode::Linear;
        break;
    case 0: break;
    default:
        throw std::invalid_argument("minFilter " + std::to_string(minFilter) +
                                    ": glTF defines 9728, 9729 and 9984-9987");
    }
    const auto wrapOf = [](int value, const char* key) {
        switch (value) {
        case 0:
        case 10497: return WrapMode::Repeat;
        case 33648: return WrapMode::MirroredRepeat;
        case 33071: return WrapMode::ClampToEdge;
        default:
            throw std::invalid_argument(std::string(key) + " " + std::to_string(value) +
                                        ": glTF defines 33071, 33648 and 10497");
        }
    };
    s.wrapU = wrapOf(wrapS, "wrapS");
    s.wrapV = wrapOf(wrapT, "wrapT");
    return s;
}

float sampleLod(const Texture& texture, const Sampler& sampler, glm::vec2 dUVdx, glm::vec2 dUVdy) {
    const float w = float(texture.width(0)), h = float(texture.height(0));
    const float rhoX = std::sqrt(dUVdx.x * w * (dUVdx.x * w) + dUVdx.y * h * (dUVdx.y * h));
    const float rhoY = std::sqrt(dUVdy.x * w * (dUVdy.x * w) + dUVdy.y * h * (dUVdy.y * h));
    const float lambdaBase = std::log2(std::max(rhoX, rhoY));
    const float lambda =
        lambdaBase + std::clamp(sampler.lodBias, -kMaxSamplerLodBias, kMaxSamplerLodBias);
    if (std::isnan(rhoX) || std::isnan(rhoY)) return std::numeric_limits<float>::quiet_NaN();
    // minLod > maxLod is undefined in the specification; the scene readers refuse it, and here
    // maxLod wins.
    return std::min(std::max(lambda, sampler.minLod), sampler.maxLod);
}

glm::vec4 sampleAtLod(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda) {
    if (!(lambda > 0.0f)) return filterLevel(texture, sampler, 0, st, sampler.magFilter);
    const float q = float(texture.levels() - 1);
    const float d = std::min(lambda, q);  // d' = clamp(lambda, 0, q), lambda > 0 here
    if (sampler.mipmapMode == MipmapMode::Nearest)
        return filterLevel(texture, sampler, int(std::ceil(d + 0.5f)) - 1, st, sampler.minFilter);
    const int hi = int(std::floor(d));
    const int lo = std::min(hi + 1, int(q));
    const float delta = d - float(hi);
    // As a lerp, for the reason filterLevel gives.
    const glm::vec4 near = filterLevel(texture, sampler, hi, st, sampler.minFilter);
    return near + delta * (filterLevel(texture, sampler, lo, st, sampler.minFilter) - near);
}

}  // namespace oitref
