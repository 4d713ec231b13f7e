// Where a pixel's samples lie when it has more than one: the standard sample locations of the
// Vulkan specification (table "Standard sample locations", VkPhysicalDeviceLimits::
// standardSampleLocations), which are Direct3D 11's standard multisample patterns
// (D3D11_STANDARD_MULTISAMPLE_PATTERN). Every location lies on the 1/16-pixel grid, so with
// limits::kSubPixelBits = 8 it is a whole number of sub-pixels and the fixed-point coverage test
// runs at it exactly.
#pragma once

#include "limits.h"

#include <array>
#include <cstdint>
#include <span>

namespace oitref {

// The sample counts a frame may take (VkSampleCountFlagBits 1 ... 16).
inline constexpr std::array<int, 5> kSampleCounts = {1, 2, 4, 8, 16};

inline constexpr bool isSampleCount(int n) {
    for (const int c : kSampleCounts)
        if (c == n) return true;
    return false;
}

// A sample's offset from the pixel centre in 1/16 pixel, x right and y down (Direct3D's table;
// Vulkan gives the same points as positions in [0, 1) from the pixel's top-left corner).
struct SampleOffset {
    std::int8_t x, y;
};

namespace detail {
inline constexpr SampleOffset kPattern1[] = {{0, 0}};
inline constexpr SampleOffset kPattern2[] = {{4, 4}, {-4, -4}};
inline constexpr SampleOffset kPattern4[] = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};
inline constexpr SampleOffset kPattern8[] = {{1, -3}, {-1, 3},  {5, 1}, {-3, -5},
                                             {-5, 5}, {-7, -1}, {3, 7}, {7, -7}};
inline constexpr SampleOffset kPattern16[] = {
    {1, 1},  {-1, -3}, {-3, 2},  {4, -1}, {-5, -2}, {2, 5},  {5, 3}, {3, -5},
    {-2, 6}, {0, -7},  {-4, -6}, {-6, 4}, {-8, 0},  {7, -4}, {6, 7}, {-7, -8}};
}  // namespace detail

// The offsets of the standard pattern of `count` samples, sample 0 first (a coverage mask's bit
// i is sample i). Empty for a count that is not one of kSampleCounts.
inline constexpr std::span<const SampleOffset> samplePattern(int count) {
    switch (count) {
    case 1: return detail::kPattern1;
    case 2: return detail::kPattern2;
    case 4: return detail::kPattern4;
    case 8: return detail::kPattern8;
    case 16: return detail::kPattern16;
    default: return {};
    }
}

// A sample's position inside its pixel in sub-pixels from the pixel's top-left corner: the
// centre (limits::kHalfPixel) plus the offset in 1/16 pixel.
inline constexpr std::int64_t kSubPixelsPerSixteenth = limits::kSubPixelScale / 16;
static_assert(kSubPixelsPerSixteenth * 16 == limits::kSubPixelScale,
              "the 1/16-pixel grid must be whole sub-pixels");
inline constexpr std::int64_t sampleSubPixelX(SampleOffset o) {
    return limits::kHalfPixel + o.x * kSubPixelsPerSixteenth;
}
inline constexpr std::int64_t sampleSubPixelY(SampleOffset o) {
    return limits::kHalfPixel + o.y * kSubPixelsPerSixteenth;
}

}  // namespace oitref
