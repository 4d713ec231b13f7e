// Heat maps: one value per pixel written as a PNG through the "inferno" colour map, with a legend
// that gives the scale (the error, SSIM, FLIP, depth-complexity and light-count maps).
#pragma once

#include <filesystem>
#include <span>

namespace oitref {

// A heat map PNG of one value per pixel (row 0 on top), mapped through the perceptually
// uniform "inferno" colour map with 0 black and maxValue (or above) bright yellow, with a
// legend below the map (the ramp, ticks at quarters, the values at 0, the middle and the end,
// 26 rows in all) and the scale in the description.
void writeHeatMapPng(const std::filesystem::path& file, int width, int height,
                     std::span<const float> values, float maxValue);

}  // namespace oitref
