// Heat maps (heat_map.h): the values scaled and mapped through OpenImageIO's inferno colour map,
// the legend's ramp, ticks and numbers (bitmap_font.h) drawn below, written atomically.
#include "heat_map.h"

#include "atomic_file.h"
#include "bitmap_font.h"
#include "oiio_write.h"
#include "printf.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace oitref {

namespace {

namespace fs = std::filesystem;

std::string legendText(float maxValue) {
    char text[160];
    std::snprintf(
        text, sizeof text,
        "oitref heat map (inferno): black = 0, yellow = %.6g; legend strip and its values "
        "below, ticks at quarters",
        double(maxValue));
    return text;
}

}  // namespace

void writeHeatMapPng(const fs::path& file, int width, int height, std::span<const float> values,
                     float maxValue) {
    // The map, then a legend: the colour ramp from 0 (left) to maxValue (right) with white
    // ticks at quarters, and under it the values at 0, the middle and the right end (only the
    // ends when the image is too narrow for three). The numbers also go into the description.
    constexpr int kGap = 4, kBar = 12, kTick = 3, kTextGap = 2;
    const int barTop = height + kGap, textTop = barTop + kBar + kTextGap;
    const int total = textTop + kGlyphHeight + 1;
    std::vector<float> scaled(std::size_t(width) * total, 0.0f);
    // A non-finite error (a NaN or infinite pixel) shows at the top of a scale set by the
    // largest finite one, which the legend gives.
    if (!std::isfinite(maxValue)) {
        maxValue = 0.0f;
        for (const float v : values)
            if (std::isfinite(v)) maxValue = std::max(maxValue, v);
    }
    const float scale = maxValue > 0.0f ? 1.0f / maxValue : 0.0f;
    for (std::size_t i = 0; i < values.size(); ++i)
        scaled[i] = std::isfinite(values[i]) ? std::min(values[i] * scale, 1.0f) : 1.0f;
    for (int y = barTop; y < barTop + kBar; ++y)
        for (int x = 0; x < width; ++x)
            scaled[std::size_t(y) * width + x] = width > 1 ? float(x) / float(width - 1) : 0.0f;
    OIIO::ImageBuf src(OIIO::ImageSpec(width, total, 1, OIIO::TypeDesc::FLOAT));
    src.set_pixels(src.roi(), OIIO::TypeDesc::FLOAT, scaled.data());
    const OIIO::ImageBuf mapped = OIIO::ImageBufAlgo::color_map(src, 0, "inferno");
    if (mapped.has_error()) throw std::runtime_error("heat map: " + mapped.geterror());
    std::vector<unsigned char> pixels(std::size_t(width) * total * 3);
    mapped.get_pixels(mapped.roi(), OIIO::TypeDesc::UINT8, pixels.data());
    const auto blackRows = [&](int y0, int y1) {
        std::fill(pixels.begin() + std::ptrdiff_t(y0) * width * 3,
                  pixels.begin() + std::ptrdiff_t(y1) * width * 3, 0);
    };
    blackRows(height, barTop);
    blackRows(barTop + kBar, total);
    for (int q = 0; q <= 4; ++q) {
        const int x = std::min(width - 1, q * (width - 1) / 4);
        for (int y = barTop + kBar - kTick; y < barTop + kBar; ++y)
            std::fill_n(&pixels[(std::size_t(y) * width + x) * 3], 3, 255);
    }
    const std::string low = "0", middle = strprintf("%.3g", double(maxValue) / 2),
                      high = strprintf("%.3g", double(maxValue));
    const bool withMiddle =
        textWidth(low) + textWidth(middle) + textWidth(high) + 2 * kGlyphAdvance <= width;
    drawText(pixels, width, total, 0, textTop, low, 255);
    if (withMiddle)
        drawText(pixels, width, total, (width - textWidth(middle)) / 2, textTop, middle, 255);
    drawText(pixels, width, total, width - textWidth(high), textTop, high, 255);
    OIIO::ImageSpec spec(width, total, 3, OIIO::TypeDesc::UINT8);
    spec.attribute("ImageDescription", legendText(maxValue));
    writeAtomically(file, [&](const fs::path& tmp) {
        writeOiio(tmp, spec, OIIO::TypeDesc::UINT8, pixels.data());
    });
}

}  // namespace oitref
