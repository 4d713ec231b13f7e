// Image files: EXR (linear float RGBA plus the AOV channels) and PNG (sRGB, for viewing) written,
// both atomically (atomic_file.h): the file appears complete under its name or not at all; and
// EXRs read back. Heat maps are heat_map.h's.
#pragma once

#include "output_channels.h"

#include "raster/image.h"

#include <filesystem>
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

// Reads an EXR written by writeExr back: RGBA, and the AOVs where present.
Image readExr(const std::filesystem::path& file);

// The channel names of an EXR, in file order.
std::vector<std::string> exrChannelNames(const std::filesystem::path& file);

// One channel of an EXR by name, row by row; throws std::runtime_error when it has none.
std::vector<float> readExrChannel(const std::filesystem::path& file, std::string_view name);

// The sRGB transfer function of a linear value in [0, 1].
float linearToSrgb(float linear);

}  // namespace oitref
