// The storage formats of a GPU's render targets and buffers, and the conversions between their
// codes and float, each by one stated rule (docs/pipeline.md "Storage formats"): what a colour,
// an accumulation, a list record or a depth value becomes when a technique stores it in a
// format narrower than float32. The rules are the Vulkan specification's ("Fixed-Point Data
// Conversions", "16-Bit Floating-Point Numbers", "Unsigned 11-Bit Floating-Point Numbers",
// "Unsigned 10-Bit Floating-Point Numbers") and the Khronos Data Format Specification's sRGB
// transfer functions; where they allow a choice, the choice is named beside the function.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace oitref {

// Colour formats (VkFormat): R8, RG8, RGBA8 UNORM, RGBA8 sRGB (colour sRGB, alpha UNORM), R16F,
// RG16F, RGBA16F, R11G11B10F (B10G11R11_UFLOAT_PACK32), RGB10A2 UNORM (A2B10G10R10_UNORM_PACK32),
// R32F, RGBA32F.
enum class ColorFormat {
    R8,
    RG8,
    RGBA8,
    RGBA8Srgb,
    R16F,
    RG16F,
    RGBA16F,
    R11G11B10F,
    RGB10A2,
    R32F,
    RGBA32F,
};
inline constexpr std::array<ColorFormat, 11> kColorFormats = {
    ColorFormat::R8,      ColorFormat::RG8,   ColorFormat::RGBA8,   ColorFormat::RGBA8Srgb,
    ColorFormat::R16F,    ColorFormat::RG16F, ColorFormat::RGBA16F, ColorFormat::R11G11B10F,
    ColorFormat::RGB10A2, ColorFormat::R32F,  ColorFormat::RGBA32F};

// Depth formats: D16 and D24 UNORM (D24 as in X8_D24_UNORM_PACK32), D32F.
enum class DepthFormat { D16, D24, D32F };
inline constexpr std::array<DepthFormat, 3> kDepthFormats = {DepthFormat::D16, DepthFormat::D24,
                                                             DepthFormat::D32F};

// The names options and frame.json use, in the enumerations' order.
inline constexpr std::string_view kColorFormatNames[] = {
    "r8",      "rg8",        "rgba8",   "rgba8-srgb", "r16f",   "rg16f",
    "rgba16f", "r11g11b10f", "rgb10a2", "r32f",       "rgba32f"};
inline constexpr std::string_view kDepthFormatNames[] = {"d16", "d24", "d32f"};
static_assert(std::size(kColorFormatNames) == kColorFormats.size());
std::string_view formatName(ColorFormat f);
std::string_view formatName(DepthFormat f);
std::optional<ColorFormat> colorFormatNamed(std::string_view name);
std::optional<DepthFormat> depthFormatNamed(std::string_view name);

// The channels a format stores (1 ... 4) and its bytes per texel.
int channelCount(ColorFormat f);
std::size_t bytesPerTexel(ColorFormat f);

// What a texel of format `f` reads back after `v` is written: each channel the format has
// converted to its code and back, a channel it lacks 0 (colour) or 1 (alpha), as a view of the
// format reads ("Format Conversion"). RGBA32F and R32F keep their channels' bits.
glm::vec4 roundTrip(ColorFormat f, glm::vec4 v);
// The same for a window depth z written into a depth buffer of format `f`.
float roundTrip(DepthFormat f, float z);

// UNORM of `bits` (1 ... 24) bits. To the code: NaN gives 0 (Direct3D 11.3's rule; Vulkan leaves
// it open), then clamped to [0, 1], then f (2^bits - 1) computed in float32 (the specification's
// product is a floating-point value, and Direct3D computes it so) and rounded to the nearest
// integer, ties to even (Vulkan: "should round to nearest"; at 24 bits the float product is
// already a whole number, which may be the farther of the two nearest codes, as Vulkan allows).
// From the code: c / (2^bits - 1), a float division.
std::uint32_t floatToUnorm(float f, int bits);
float unormToFloat(std::uint32_t code, int bits);

// IEEE 754 binary16: round to nearest, ties to even; a magnitude of 65520 or more (halfway to
// 2^16 and beyond) becomes an infinity of its sign (Vulkan allows the largest finite value or
// infinity; IEEE's rounding gives infinity); subnormals kept, not flushed; NaN stays NaN (a
// quiet NaN of its sign, without its payload; read back, a canonical quiet NaN).
std::uint16_t floatToHalf(float f);
float halfToFloat(std::uint16_t code);

// Unsigned floats of 5 exponent bits (bias 15) and `mantissaBits` mantissa bits: 6 for the
// 11-bit R and G of R11G11B10F, 5 for its 10-bit B. As Vulkan states: finite values round to the
// closest representable finite value (ties to even, the choice here), so negative values give 0
// and values beyond the largest finite one (65024 for 11 bits, 64512 for 10) give it; -infinity
// gives 0, +infinity infinity, NaN NaN.
std::uint32_t floatToUnsignedFloat(float f, int mantissaBits);
float unsignedFloatToFloat(std::uint32_t code, int mantissaBits);

// 8-bit sRGB colour. To the code: NaN gives 0, clamped to [0, 1], the sRGB OETF (12.92 v below
// 0.0031308, 1.055 v^(1/2.4) - 0.055 above) in double, times 255, rounded to nearest, ties to
// even. From the code: the sRGB EOTF in double, rounded once to float (shading/texture.h
// decodeSrgb8, the texels' decode).
std::uint8_t linearToSrgb8(float v);
float srgb8ToLinear(std::uint8_t code);

}  // namespace oitref
