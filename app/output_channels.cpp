// The output channel table (output_channels.h).
#include "output_channels.h"

#include <array>
#include <limits>

namespace oitref {

namespace {

bool always(const FrameChannels&) {
    return true;
}

template <int C> float color(const FrameChannels& f, std::size_t i) {
    return f.image.color[i][C];
}
template <int C> void storeColor(Image& image, std::size_t i, float v) {
    image.color[i][C] = v;
}

constexpr std::array kChannels = {
    OutputChannel{"R", "premultiplied linear red", &always, &color<0>, &storeColor<0>},
    OutputChannel{"G", "premultiplied linear green", &always, &color<1>, &storeColor<1>},
    OutputChannel{"B", "premultiplied linear blue", &always, &color<2>, &storeColor<2>},
    OutputChannel{"A", "alpha: the pixel's coverage", &always, &color<3>, &storeColor<3>},
    OutputChannel{"Z",
                  "window depth of the nearest opaque surface, 1 where none (early-termination "
                  "strategies: in front of saturation)",
                  &always, [](const FrameChannels& f, std::size_t i) { return f.image.depth[i]; },
                  [](Image& image, std::size_t i, float v) { image.depth[i] = v; }},
    OutputChannel{
        "transparentCount",
        "transparent fragments composited in front of the opaque surface (the "
        "reference: the pixel's depth complexity)",
        &always,
        [](const FrameChannels& f, std::size_t i) { return float(f.image.transparentCount[i]); },
        [](Image& image, std::size_t i, float v) {
            // A file's value may be anything: NaN and negatives read as 0, the rest saturate.
            image.transparentCount[i] = !(v > 0.0f) ? 0u
                                        : v >= 4294967040.0f
                                            ? std::numeric_limits<std::uint32_t>::max()
                                            : static_cast<std::uint32_t>(v);
        }},
    OutputChannel{"edgeAmbiguous",
                  "1 where a triangle edge passes within float rounding of the pixel centre "
                  "(the reference's mask; docs/reference.md)",
                  [](const FrameChannels& f) { return !f.edgeAmbiguous.empty(); },
                  [](const FrameChannels& f, std::size_t i) { return float(f.edgeAmbiguous[i]); }},
    OutputChannel{"magnitude",
                  "the reference's sum of the magnitudes entering the pixel's composite: the M "
                  "of the exact bound (4n + 8) u M",
                  [](const FrameChannels& f) { return !f.magnitude.empty(); },
                  [](const FrameChannels& f, std::size_t i) { return f.magnitude[i]; }},
    OutputChannel{"lightCount", "lights of the pixel's light-grid cell (--light-culling)",
                  [](const FrameChannels& f) { return !f.lightCount.empty(); },
                  [](const FrameChannels& f, std::size_t i) { return f.lightCount[i]; }},
};

}  // namespace

std::span<const OutputChannel> outputChannels() {
    return kChannels;
}

std::vector<const OutputChannel*> channelsOf(const FrameChannels& frame) {
    std::vector<const OutputChannel*> present;
    for (const OutputChannel& c : kChannels)
        if (c.present(frame)) present.push_back(&c);
    return present;
}

const OutputChannel* findOutputChannel(std::string_view name) {
    for (const OutputChannel& c : kChannels)
        if (c.name == name) return &c;
    return nullptr;
}

}  // namespace oitref
