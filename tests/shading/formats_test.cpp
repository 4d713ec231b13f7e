// The storage formats' conversions against oracles that share none of their code: every code
// of every UNORM width up to 16 bits (24 sampled), every binary16 code, every 11- and 10-bit
// unsigned float code and every sRGB code decoded from the formats' definitions; values to codes
// checked at every rounding boundary (the midpoints between neighbouring codes and the floats
// beside them) and at random values against a search for the nearest code; the named formats' round
// trips.
#include "shading/formats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace oitref {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

float below(float x) {
    return std::nextafter(x, -kInf);
}
float above(float x) {
    return std::nextafter(x, kInf);
}

// The code a rounding to nearest, ties to even, gives for the real r among the values of
// `values` (ascending): found by search, not arithmetic.
std::uint32_t nearestTiesToEven(double r, const std::vector<double>& values) {
    std::uint32_t best = 0;
    for (std::uint32_t c = 1; c < values.size(); ++c) {
        const double d = std::abs(values[c] - r), b = std::abs(values[best] - r);
        if (d < b || (d == b && c % 2 == 0)) best = c;
    }
    return best;
}

// --- UNORM ---

std::vector<double> unormValues(int bits) {
    const std::uint32_t top = (1u << bits) - 1u;
    std::vector<double> v(top + 1);
    for (std::uint32_t c = 0; c <= top; ++c) v[c] = double(c);  // on the integer scale
    return v;
}

TEST(Unorm, EveryCodeDecodesToItsQuotient) {
    for (const int bits : {1, 2, 8, 10, 16, 24}) {
        const std::uint32_t top = (1u << bits) - 1u;
        for (std::uint32_t c = 0; c <= top; c += bits <= 16 ? 1u : 251u) {
            // c / (2^b - 1) in double, rounded once to float: the correctly rounded quotient.
            const float expected = float(double(c) / double(top));
            ASSERT_EQ(unormToFloat(c, bits), expected) << bits << " bits, code " << c;
            ASSERT_EQ(floatToUnorm(expected, bits), c) << bits << " bits, code " << c;
        }
    }
}

// The rule: NaN 0, clamp, the product f (2^b - 1) in float, the integer nearest to it (ties to
// even) by search. Checked at each midpoint between codes, at the floats beside it, and at
// random values.
TEST(Unorm, EncodesToTheNearestCodeOfTheFloatProduct) {
    std::mt19937 rng(11);
    for (const int bits : {1, 2, 8, 10, 16, 24}) {
        const std::uint32_t top = (1u << bits) - 1u;
        const std::vector<double> values = unormValues(bits);
        const auto check = [&](float f) {
            const float clamped = std::isnan(f) ? 0.0f : std::clamp(f, 0.0f, 1.0f);
            const float product = clamped * float(top);
            // Bounded search around the product keeps 16 bits fast: the nearest code is within 1.
            std::uint32_t expected;
            if (bits <= 10) {
                expected = nearestTiesToEven(product, values);
            } else {
                const auto lo = std::uint32_t(std::max(0.0, std::floor(double(product)) - 1.0));
                const auto hi = std::min(top, lo + 3u);
                expected = lo;
                for (std::uint32_t c = lo; c <= hi; ++c) {
                    const double d = std::abs(double(c) - product);
                    const double b = std::abs(double(expected) - product);
                    if (d < b || (d == b && c % 2 == 0)) expected = c;
                }
            }
            ASSERT_EQ(floatToUnorm(f, bits), expected) << bits << " bits, f " << f;
        };
        // Every midpoint up to 16 bits; at 24 bits (D24) every 997th.
        const std::uint32_t stride = bits <= 16 ? 1u : 997u;
        for (std::uint32_t c = 0; c < top; c += stride) {
            const float mid = float((double(c) + 0.5) / double(top));
            for (float f : {below(below(mid)), below(mid), mid, above(mid), above(above(mid))})
                check(f);
        }
        std::uniform_real_distribution<float> u(-0.25f, 1.25f);
        for (int n = 0; n < 20000; ++n) check(u(rng));
        for (float f : {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, kInf, -kInf, kNaN, 1e-40f}) check(f);
    }
    // Ties go to the even code: 0.5 of 255 is 127.5, which rounds to 128; of 65535, 32767.5
    // to 32768.
    EXPECT_EQ(floatToUnorm(0.5f, 8), 128u);
    EXPECT_EQ(floatToUnorm(0.5f, 16), 32768u);
    EXPECT_EQ(floatToUnorm(0.5f, 1), 0u);   // 0.5 is a tie: to even, where ties away give 1
    EXPECT_EQ(floatToUnorm(0.75f, 2), 2u);  // 2.25: no tie, the nearest
    EXPECT_EQ(floatToUnorm(kNaN, 8), 0u);
}

// --- binary16 ---

// The value of half code h from the IEEE definition, in double.
double halfValue(std::uint16_t h) {
    const double sign = (h & 0x8000u) ? -1.0 : 1.0;
    const int e = (h >> 10) & 31, m = h & 1023;
    if (e == 0) return sign * m * std::pow(2.0, -24);
    if (e == 31) return m ? std::numeric_limits<double>::quiet_NaN() : sign * HUGE_VAL;
    return sign * (1.0 + m / 1024.0) * std::pow(2.0, e - 15);
}

TEST(Half, EveryCodeDecodesToItsIeeeValueAndBack) {
    for (std::uint32_t h = 0; h < 0x10000u; ++h) {
        const double v = halfValue(std::uint16_t(h));
        const float got = halfToFloat(std::uint16_t(h));
        if (std::isnan(v)) {
            ASSERT_TRUE(std::isnan(got)) << std::hex << h;
            ASSERT_TRUE(std::isnan(halfToFloat(floatToHalf(got))));
            continue;
        }
        ASSERT_EQ(double(got), v) << std::hex << h;
        ASSERT_EQ(floatToHalf(got), h) << std::hex << h;  // -0 keeps its sign
    }
}

// Between each pair of neighbouring positive halves: the midpoint goes to the even one, the
// floats beside it to the nearer one; past the largest, 65520 and beyond to infinity.
TEST(Half, RoundsToTheNearestTiesToEvenAndOverflowsToInfinity) {
    for (std::uint16_t h = 0; h < 0x7bffu; ++h) {
        const double lo = halfValue(h), hi = halfValue(std::uint16_t(h + 1));
        const float mid = float((lo + hi) / 2.0);  // 12 significant bits: exact in float
        ASSERT_EQ(double(mid), (lo + hi) / 2.0);
        const std::uint16_t even = h % 2 == 0 ? h : std::uint16_t(h + 1);
        ASSERT_EQ(floatToHalf(mid), even) << std::hex << h;
        ASSERT_EQ(floatToHalf(below(mid)), h) << std::hex << h;
        ASSERT_EQ(floatToHalf(above(mid)), h + 1) << std::hex << h;
        ASSERT_EQ(floatToHalf(-mid), even | 0x8000u) << std::hex << h;
    }
    EXPECT_EQ(floatToHalf(below(65520.0f)), 0x7bffu);
    EXPECT_EQ(floatToHalf(65520.0f), 0x7c00u);
    EXPECT_EQ(floatToHalf(-1e30f), 0xfc00u);
    EXPECT_EQ(floatToHalf(kInf), 0x7c00u);
    EXPECT_TRUE(std::isnan(halfToFloat(floatToHalf(kNaN))));
    EXPECT_EQ(floatToHalf(1e-10f), 0u);  // below half the smallest subnormal
}

// --- unsigned 11- and 10-bit floats ---

double unsignedValue(std::uint32_t code, int mantissaBits) {
    const int e = int(code >> mantissaBits) & 31;
    const double m = double(code & ((1u << mantissaBits) - 1u)) / double(1u << mantissaBits);
    if (e == 0) return m * std::pow(2.0, -14);
    if (e == 31) return m > 0 ? std::numeric_limits<double>::quiet_NaN() : HUGE_VAL;
    return (1.0 + m) * std::pow(2.0, e - 15);
}

TEST(UnsignedFloat, EveryCodeDecodesAndEveryBoundaryRoundsAsVulkanSays) {
    for (const int mantissaBits : {6, 5}) {
        const std::uint32_t codes = 1u << (5 + mantissaBits);
        const std::uint32_t largest = (31u << mantissaBits) - 1u;
        for (std::uint32_t c = 0; c < codes; ++c) {
            const double v = unsignedValue(c, mantissaBits);
            const float got = unsignedFloatToFloat(c, mantissaBits);
            if (std::isnan(v)) {
                ASSERT_TRUE(std::isnan(got));
                continue;
            }
            ASSERT_EQ(double(got), v) << mantissaBits << " " << c;
            ASSERT_EQ(floatToUnsignedFloat(got, mantissaBits), c) << mantissaBits << " " << c;
        }
        for (std::uint32_t c = 0; c < largest; ++c) {
            const double lo = unsignedValue(c, mantissaBits);
            const double hi = unsignedValue(c + 1, mantissaBits);
            const float mid = float((lo + hi) / 2.0);
            ASSERT_EQ(double(mid), (lo + hi) / 2.0);
            ASSERT_EQ(floatToUnsignedFloat(mid, mantissaBits), c % 2 == 0 ? c : c + 1);
            ASSERT_EQ(floatToUnsignedFloat(below(mid), mantissaBits), c);
            ASSERT_EQ(floatToUnsignedFloat(above(mid), mantissaBits), c + 1);
        }
        // Vulkan: negative values and -infinity to 0, finite values beyond the largest to it,
        // +infinity to infinity, NaN to NaN.
        const double top = unsignedValue(largest, mantissaBits);
        EXPECT_EQ(top, mantissaBits == 6 ? 65024.0 : 64512.0);
        EXPECT_EQ(floatToUnsignedFloat(-1.0f, mantissaBits), 0u);
        EXPECT_EQ(floatToUnsignedFloat(-kInf, mantissaBits), 0u);
        EXPECT_EQ(floatToUnsignedFloat(1e30f, mantissaBits), largest);
        EXPECT_EQ(floatToUnsignedFloat(70000.0f, mantissaBits), largest);
        EXPECT_EQ(floatToUnsignedFloat(kInf, mantissaBits), 31u << mantissaBits);
        EXPECT_TRUE(std::isnan(
            unsignedFloatToFloat(floatToUnsignedFloat(kNaN, mantissaBits), mantissaBits)));
    }
}

// --- sRGB ---

// The sRGB EOTF and OETF in long double (Khronos Data Format Specification, "sRGB transfer
// functions").
long double eotf(long double s) {
    return s <= 0.04045L ? s / 12.92L : std::pow((s + 0.055L) / 1.055L, 2.4L);
}
long double oetf(long double v) {
    return v <= 0.0031308L ? 12.92L * v : 1.055L * std::pow(v, 1.0L / 2.4L) - 0.055L;
}

TEST(Srgb, EveryCodeDecodesToTheEotfAndBack) {
    for (int c = 0; c < 256; ++c) {
        const float got = srgb8ToLinear(std::uint8_t(c));
        // Rounded once: the float nearest to the EOTF (in long double here), which the double
        // the implementation rounds from is close enough to give.
        ASSERT_EQ(got, float(eotf(c / 255.0L))) << c;
        ASSERT_EQ(linearToSrgb8(got), c) << c;
    }
}

// The code whose value is nearest to the OETF of v, on the integer scale, found by search,
// against the encoder at random values and beside every boundary between codes.
TEST(Srgb, EncodesToTheNearestCodeOfTheOetf) {
    std::vector<double> values(256);
    for (int c = 0; c < 256; ++c) values[std::size_t(c)] = c;
    const auto check = [&](float v) {
        const float clamped = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
        const std::uint32_t expected = nearestTiesToEven(double(oetf(clamped) * 255.0L), values);
        ASSERT_EQ(linearToSrgb8(v), expected) << v;
    };
    for (int c = 0; c < 255; ++c) {
        const float boundary = float(eotf((c + 0.5L) / 255.0L));
        for (float v :
             {below(below(boundary)), below(boundary), above(boundary), above(above(boundary))})
            check(v);
    }
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-0.1f, 1.1f);
    for (int n = 0; n < 100000; ++n) check(u(rng));
    for (float v : {0.0f, 1.0f, kInf, -kInf, kNaN, 1e-30f}) check(v);
}

// --- the named formats ---

TEST(ColorFormats, NamesChannelsAndRoundTrips) {
    for (const ColorFormat f : kColorFormats) {
        EXPECT_EQ(colorFormatNamed(formatName(f)), f);
        EXPECT_GE(channelCount(f), 1);
    }
    EXPECT_FALSE(colorFormatNamed("rgba9"));
    EXPECT_FALSE(colorFormatNamed("RGBA8"));
    for (const DepthFormat f : kDepthFormats) EXPECT_EQ(depthFormatNamed(formatName(f)), f);
    EXPECT_FALSE(depthFormatNamed("d32"));

    const glm::vec4 v{0.3f, 0.6f, 0.9f, 0.45f};
    const auto unorm = [](float x, int bits) { return unormToFloat(floatToUnorm(x, bits), bits); };
    const auto half = [](float x) { return halfToFloat(floatToHalf(x)); };
    // A channel the format lacks reads 0, alpha 1.
    EXPECT_EQ(roundTrip(ColorFormat::R8, v), glm::vec4(unorm(0.3f, 8), 0, 0, 1));
    EXPECT_EQ(roundTrip(ColorFormat::RG8, v), glm::vec4(unorm(0.3f, 8), unorm(0.6f, 8), 0, 1));
    EXPECT_EQ(roundTrip(ColorFormat::RGBA8, v),
              glm::vec4(unorm(0.3f, 8), unorm(0.6f, 8), unorm(0.9f, 8), unorm(0.45f, 8)));
    EXPECT_EQ(roundTrip(ColorFormat::RGBA8Srgb, v),
              glm::vec4(srgb8ToLinear(linearToSrgb8(0.3f)), srgb8ToLinear(linearToSrgb8(0.6f)),
                        srgb8ToLinear(linearToSrgb8(0.9f)), unorm(0.45f, 8)));
    EXPECT_EQ(roundTrip(ColorFormat::R16F, v), glm::vec4(half(0.3f), 0, 0, 1));
    EXPECT_EQ(roundTrip(ColorFormat::RGBA16F, v),
              glm::vec4(half(0.3f), half(0.6f), half(0.9f), half(0.45f)));
    EXPECT_EQ(roundTrip(ColorFormat::R11G11B10F, v).a, 1.0f);
    EXPECT_EQ(roundTrip(ColorFormat::RGB10A2, v).a, unorm(0.45f, 2));
    EXPECT_EQ(roundTrip(ColorFormat::R32F, v), glm::vec4(0.3f, 0, 0, 1));
    EXPECT_EQ(roundTrip(ColorFormat::RGBA32F, v), v);
    // Half keeps what 8 bits cannot: a value above 1, and a negative one.
    EXPECT_EQ(roundTrip(ColorFormat::RGBA16F, glm::vec4(3.0f, -0.5f, 0, 1)),
              glm::vec4(3.0f, -0.5f, 0, 1));
    EXPECT_EQ(roundTrip(ColorFormat::RGBA8, glm::vec4(3.0f, -0.5f, 0, 1)), glm::vec4(1, 0, 0, 1));

    EXPECT_EQ(roundTrip(DepthFormat::D32F, 0.123456789f), 0.123456789f);
    EXPECT_EQ(roundTrip(DepthFormat::D16, 0.5f), float(32768.0 / 65535.0));
    EXPECT_EQ(roundTrip(DepthFormat::D24, 1.0f), 1.0f);
    EXPECT_EQ(roundTrip(DepthFormat::D24, 0.0f), 0.0f);
}

}  // namespace
}  // namespace oitref
