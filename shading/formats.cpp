// The storage formats' names, sizes and conversions (formats.h): each channel's code by the rule
// its declaration states, and a texel's round trip through a format.
#include "formats.h"

#include "texture.h"

#include <bit>
#include <cmath>

namespace oitref {

namespace {

// Channels and bytes per texel, in ColorFormat's order.
struct ColorFormatInfo {
    int channels;
    std::size_t bytes;
};
constexpr ColorFormatInfo kColorInfo[] = {{1, 1}, {2, 2}, {4, 4}, {4, 4}, {1, 2}, {2, 4},
                                          {4, 8}, {3, 4}, {4, 4}, {1, 4}, {4, 16}};
static_assert(std::size(kColorInfo) == kColorFormats.size());

const ColorFormatInfo& info(ColorFormat f) {
    return kColorInfo[std::size_t(f)];
}

}  // namespace

std::string_view formatName(ColorFormat f) {
    return kColorFormatNames[std::size_t(f)];
}

std::string_view formatName(DepthFormat f) {
    return kDepthFormatNames[std::size_t(f)];
}

std::optional<ColorFormat> colorFormatNamed(std::string_view name) {
    for (const ColorFormat f : kColorFormats)
        if (formatName(f) == name) return f;
    return std::nullopt;
}

std::optional<DepthFormat> depthFormatNamed(std::string_view name) {
    for (const DepthFormat f : kDepthFormats)
        if (formatName(f) == name) return f;
    return std::nullopt;
}

int channelCount(ColorFormat f) {
    return info(f).channels;
}

std::size_t bytesPerTexel(ColorFormat f) {
    return info(f).bytes;
}

std::uint32_t floatToUnorm(float f, int bits) {
    const float clamped = f > 0.0f ? (f < 1.0f ? f : 1.0f) : 0.0f;  // NaN to 0
    const float scale = float((std::uint32_t{1} << bits) - 1u);
    return std::uint32_t(std::nearbyint(clamped * scale));
}

float unormToFloat(std::uint32_t code, int bits) {
    return float(code) / float((std::uint32_t{1} << bits) - 1u);
}

std::uint16_t floatToHalf(float x) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    const std::uint16_t sign = std::uint16_t((bits >> 16) & 0x8000u);
    const float a = std::abs(x);
    if (std::isnan(a)) return std::uint16_t(sign | 0x7e00u);
    // 65520 is halfway between the largest half, 65504, and 2^16: it and above round to inf.
    if (a >= 65520.0f) return std::uint16_t(sign | 0x7c00u);
    if (a < 0x1p-14f) {
        // Subnormal: a multiple of 2^-24, rounded to nearest even by nearbyint; 1024 of them
        // carry into the smallest normal, whose code is 1024.
        return std::uint16_t(sign | std::uint16_t(std::nearbyint(a * 0x1p24f)));
    }
    int e;
    const float m = std::frexp(a, &e);  // a = m 2^e, m in [0.5, 1)
    // 11 significant bits: m 2^11 in [1024, 2048], rounded; 2048 carries into the exponent.
    const std::uint32_t significand = std::uint32_t(std::nearbyint(std::ldexp(m, 11)));
    const std::uint32_t biased = std::uint32_t(e - 1 + 15);
    return std::uint16_t(sign | ((biased << 10) + (significand - 1024u)));
}

float halfToFloat(std::uint16_t h) {
    const float sign = (h & 0x8000u) ? -1.0f : 1.0f;
    const int exponent = (h >> 10) & 0x1f;
    const int fraction = h & 0x3ff;
    if (exponent == 0) return sign * std::ldexp(float(fraction), -24);
    if (exponent == 31) return fraction ? std::nanf("") : sign * INFINITY;
    return sign * std::ldexp(float(fraction + 1024), exponent - 25);
}

std::uint32_t floatToUnsignedFloat(float x, int mantissaBits) {
    const std::uint32_t one = std::uint32_t{1} << mantissaBits;  // the implicit bit
    const std::uint32_t infinity = 31u << mantissaBits;
    if (std::isnan(x)) return infinity | 1u;
    if (x == INFINITY) return infinity;
    if (!(x > 0.0f)) return 0;                    // negative, -infinity, zero
    const std::uint32_t largest = infinity - 1u;  // exponent 30, every mantissa bit set
    if (x >= unsignedFloatToFloat(largest, mantissaBits)) return largest;
    if (x < 0x1p-14f) {
        // Subnormal: a multiple of 2^(-14 - mantissaBits); `one` of them is the smallest normal.
        return std::uint32_t(std::nearbyint(std::ldexp(x, 14 + mantissaBits)));
    }
    int e;
    const float m = std::frexp(x, &e);  // x = m 2^e, m in [0.5, 1)
    const std::uint32_t significand =
        std::uint32_t(std::nearbyint(std::ldexp(m, mantissaBits + 1)));  // in [one, 2 one]
    const std::uint32_t biased = std::uint32_t(e - 1 + 15);
    return (biased << mantissaBits) + (significand - one);
}

float unsignedFloatToFloat(std::uint32_t code, int mantissaBits) {
    const int exponent = int(code >> mantissaBits) & 0x1f;
    const int fraction = int(code & ((std::uint32_t{1} << mantissaBits) - 1u));
    if (exponent == 0) return std::ldexp(float(fraction), -14 - mantissaBits);
    if (exponent == 31) return fraction ? std::nanf("") : INFINITY;
    return std::ldexp(float(fraction + (1 << mantissaBits)), exponent - 15 - mantissaBits);
}

std::uint8_t linearToSrgb8(float v) {
    const double c = v > 0.0f ? (v < 1.0f ? double(v) : 1.0) : 0.0;  // NaN to 0
    const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
    return std::uint8_t(std::nearbyint(s * 255.0));
}

float srgb8ToLinear(std::uint8_t code) {
    return decodeSrgb8(code);
}

glm::vec4 roundTrip(ColorFormat f, glm::vec4 v) {
    const auto unorm = [](float x, int bits) { return unormToFloat(floatToUnorm(x, bits), bits); };
    const auto half = [](float x) { return halfToFloat(floatToHalf(x)); };
    const auto small = [](float x, int mantissaBits) {
        return unsignedFloatToFloat(floatToUnsignedFloat(x, mantissaBits), mantissaBits);
    };
    switch (f) {
    case ColorFormat::R8: return {unorm(v.r, 8), 0.0f, 0.0f, 1.0f};
    case ColorFormat::RG8: return {unorm(v.r, 8), unorm(v.g, 8), 0.0f, 1.0f};
    case ColorFormat::RGBA8: return {unorm(v.r, 8), unorm(v.g, 8), unorm(v.b, 8), unorm(v.a, 8)};
    case ColorFormat::RGBA8Srgb:
        return {srgb8ToLinear(linearToSrgb8(v.r)), srgb8ToLinear(linearToSrgb8(v.g)),
                srgb8ToLinear(linearToSrgb8(v.b)), unorm(v.a, 8)};
    case ColorFormat::R16F: return {half(v.r), 0.0f, 0.0f, 1.0f};
    case ColorFormat::RG16F: return {half(v.r), half(v.g), 0.0f, 1.0f};
    case ColorFormat::RGBA16F: return {half(v.r), half(v.g), half(v.b), half(v.a)};
    case ColorFormat::R11G11B10F: return {small(v.r, 6), small(v.g, 6), small(v.b, 5), 1.0f};
    case ColorFormat::RGB10A2:
        return {unorm(v.r, 10), unorm(v.g, 10), unorm(v.b, 10), unorm(v.a, 2)};
    case ColorFormat::R32F: return {v.r, 0.0f, 0.0f, 1.0f};
    case ColorFormat::RGBA32F: return v;
    }
    return v;
}

float roundTrip(DepthFormat f, float z) {
    switch (f) {
    case DepthFormat::D16: return unormToFloat(floatToUnorm(z, 16), 16);
    case DepthFormat::D24: return unormToFloat(floatToUnorm(z, 24), 24);
    case DepthFormat::D32F: return z;
    }
    return z;
}

}  // namespace oitref
