// Writing images: EXR (linear float RGBA plus the AOV channels) and PNG (sRGB, for viewing),
// both atomically: the file appears complete under its name or not at all.
#pragma once

#include "raster/image.h"

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace oitref {

// EXR channels R, G, B, A (premultiplied linear, as EXR expects), Z (opaque window depth) and
// transparentCount, plus edgeAmbiguous (0/1) when a mask is given (the reference's) and
// lightCount (the lights of the pixel's light-grid cell) when counts are given. Throws
// std::runtime_error on failure, leaving no file behind.
void writeExr(const std::filesystem::path& file, const Image& image,
              std::span<const std::uint8_t> edgeAmbiguous = {},
              std::span<const float> lightCount = {});

// 8-bit sRGB PNG with straight alpha.
void writePng(const std::filesystem::path& file, const Image& image);

// A heat map PNG of one value per pixel (row 0 on top), mapped through the perceptually
// uniform "inferno" colour map with 0 black and maxValue (or above) bright yellow, with a
// legend below the map (the ramp, ticks at quarters, the values at 0, the middle and the end,
// 26 rows in all) and the scale in the description.
void writeHeatMapPng(const std::filesystem::path& file, int width, int height,
                     std::span<const float> values, float maxValue);

// Writes `text` to `file` atomically.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

// Reads an EXR written by writeExr back: RGBA, and the AOVs where present.
Image readExr(const std::filesystem::path& file);

// The sRGB transfer function of a linear value in [0, 1].
float linearToSrgb(float linear);

}  // namespace oitref
