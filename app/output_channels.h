// The one table of what a frame's output holds per pixel (its channels, or AOVs): the EXR
// channel name, what it means, when a frame has it, where its value comes from and, for the
// image's own, where it goes back. writeExr writes the channels of the table a frame has, readExr
// reads the image's back through `store`, and `--debug-pixel` prints them at the pixel; adding an
// AOV is one row in output_channels.cpp (and, if new, its source in FrameChannels).
#pragma once

#include "raster/image.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace oitref {

// Where a frame's channels come from: the image (colour, depth, transparent count) and what
// the reference or the light grid adds; an empty span is a channel this frame does not have.
struct FrameChannels {
    const Image& image;
    std::span<const std::uint8_t> edgeAmbiguous = {};  // the reference's edge mask
    std::span<const float> magnitude = {};             // the reference's exact-bound magnitude
    std::span<const float> lightCount = {};            // lights of the pixel's light-grid cell
};

struct OutputChannel {
    std::string_view name;     // the EXR channel
    std::string_view meaning;  // one line (docs/reference.md "Output channels")
    bool (*present)(const FrameChannels&);
    float (*value)(const FrameChannels&, std::size_t pixel);
    // The channels an Image holds: the value read from a file into the image's pixel (readExr).
    // Null for what the reference or the light grid add beside the image.
    void (*store)(Image&, std::size_t pixel, float) = nullptr;
};

// R, G, B, A first (premultiplied linear), then the AOVs.
std::span<const OutputChannel> outputChannels();

// The table's channels this frame has, in table order (R, G, B, A always first; an EXR file
// keeps them sorted by name).
std::vector<const OutputChannel*> channelsOf(const FrameChannels& frame);

// The channel named so; nullptr when there is none.
const OutputChannel* findOutputChannel(std::string_view name);

}  // namespace oitref
