// Writing images: EXR (linear float RGBA plus the AOV channels) and PNG (sRGB, for viewing),
// both atomically: the file appears complete under its name or not at all.
#pragma once

#include "output_channels.h"

#include "raster/image.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

// EXR of the frame's channels (output_channels.h: R, G, B, A premultiplied linear, as EXR
// expects, Z, transparentCount, and the optional AOVs the frame has). Throws
// std::runtime_error on failure, leaving no file behind.
void writeExr(const std::filesystem::path& file, const FrameChannels& frame);

// 8-bit sRGB PNG with straight alpha.
void writePng(const std::filesystem::path& file, const Image& image);

// A heat map PNG of one value per pixel (row 0 on top), mapped through the perceptually
// uniform "inferno" colour map with 0 black and maxValue (or above) bright yellow, with a
// legend below the map (the ramp, ticks at quarters, the values at 0, the middle and the end,
// 26 rows in all) and the scale in the description.
void writeHeatMapPng(const std::filesystem::path& file, int width, int height,
                     std::span<const float> values, float maxValue);

// Runs write(tmp) on a temporary file beside `file`, then renames it to `file`; removes it if
// anything fails, with an error naming `file`. Refuses first, with SceneError, when `file` is
// a file this run read (scenes/input_file.h): an output never replaces an input.
void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path&)>& write);

// Writes `text` to `file` atomically.
void writeTextFile(const std::filesystem::path& file, const std::string& text);

// `path` absolute and lexically normal, without a trailing separator: "out/", "out/." and
// "out" are one path.
std::filesystem::path normalPath(const std::filesystem::path& path);

// Checks, before any work, that `file` can be written later: it names a file (not a folder)
// whose folder exists and is writable, or whose folder is `madeLater` (the run's --out, which it
// creates). Throws InputError starting with `what` otherwise.
void checkWritableFile(const std::filesystem::path& file, const std::string& what,
                       const std::optional<std::filesystem::path>& madeLater = std::nullopt);

// Reads an EXR written by writeExr back: RGBA, and the AOVs where present.
Image readExr(const std::filesystem::path& file);

// The channel names of an EXR, in file order.
std::vector<std::string> exrChannelNames(const std::filesystem::path& file);

// One channel of an EXR by name, row by row; throws std::runtime_error when it has none.
std::vector<float> readExrChannel(const std::filesystem::path& file, std::string_view name);

// The sRGB transfer function of a linear value in [0, 1].
float linearToSrgb(float linear);

}  // namespace oitref
