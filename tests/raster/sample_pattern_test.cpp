// The standard sample locations (raster/sample_pattern.h) against the Vulkan specification's
// table, written out here as positions in [0, 1): every count, every sample, exactly.
#include "raster/sample_pattern.h"

#include <gtest/gtest.h>

#include <vector>

namespace oitref {
namespace {

// The Vulkan specification's table "Standard sample locations", as positions in [0, 1) from the
// pixel's top-left corner, written out here apart from raster/sample_pattern.h's 1/16 offsets.
struct Location {
    double x, y;
};
const std::vector<std::vector<Location>> kVulkanTable = {
    {{0.5, 0.5}},
    {{0.75, 0.75}, {0.25, 0.25}},
    {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}},
    {{0.5625, 0.3125},
     {0.4375, 0.6875},
     {0.8125, 0.5625},
     {0.3125, 0.1875},
     {0.1875, 0.8125},
     {0.0625, 0.4375},
     {0.6875, 0.9375},
     {0.9375, 0.0625}},
    {{0.5625, 0.5625},
     {0.4375, 0.3125},
     {0.3125, 0.625},
     {0.75, 0.4375},
     {0.1875, 0.375},
     {0.625, 0.8125},
     {0.8125, 0.6875},
     {0.6875, 0.1875},
     {0.375, 0.875},
     {0.5, 0.0625},
     {0.25, 0.125},
     {0.125, 0.75},
     {0.0, 0.5},
     {0.9375, 0.25},
     {0.875, 0.9375},
     {0.0625, 0.0}},
};

TEST(SamplePattern, IsTheSpecificationsTableOnTheSubPixelGrid) {
    ASSERT_EQ(kVulkanTable.size(), kSampleCounts.size());
    for (std::size_t i = 0; i < kSampleCounts.size(); ++i) {
        const int count = kSampleCounts[i];
        EXPECT_TRUE(isSampleCount(count));
        const auto pattern = samplePattern(count);
        ASSERT_EQ(pattern.size(), std::size_t(count));
        for (int s = 0; s < count; ++s) {
            const Location expected = kVulkanTable[i][std::size_t(s)];
            EXPECT_EQ(double(sampleSubPixelX(pattern[std::size_t(s)])) / 256.0, expected.x)
                << count << " samples, sample " << s;
            EXPECT_EQ(double(sampleSubPixelY(pattern[std::size_t(s)])) / 256.0, expected.y)
                << count << " samples, sample " << s;
        }
    }
    for (const int bad : {0, 3, 5, 32, -4}) {
        EXPECT_FALSE(isSampleCount(bad));
        EXPECT_TRUE(samplePattern(bad).empty());
    }
}

}  // namespace
}  // namespace oitref
