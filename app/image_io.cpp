// EXR, PNG and heat-map (inferno ramp and legend) writing through OpenImageIO, each via a temporary
// file and a rename, and reading EXRs back (image_io.h).
#include "image_io.h"

#include "bitmap_font.h"
#include "exit_status.h"
#include "image_input.h"
#include "output_channels.h"
#include "printf.h"

#include "scenes/input_file.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <vector>

#include <unistd.h>

namespace oitref {

namespace {

namespace fs = std::filesystem;

// A temporary name next to the target, so that the final rename stays on one file system.
fs::path temporaryPath(const fs::path& file) {
    std::random_device rd;
    // Hidden, unique, and with the same extension, which OpenImageIO picks the format by.
    std::string name = ".";
    name += file.filename().string();
    name += ".tmp";
    name += std::to_string(rd() & 0xffffff);
    name += file.extension().string();
    return file.parent_path() / name;
}

void writeOiio(const fs::path& file, const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
               const void* pixels) {
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw std::runtime_error("no image writer: " + OIIO::geterror());
    // OpenImageIO stamps files with the time of writing unless told a DateTime; an empty one
    // keeps a render's files bit-identical from run to run.
    OIIO::ImageSpec stamped = spec;
    stamped.attribute("DateTime", "");
    errno = 0;
    if (!out->open(file.string(), stamped) || !out->write_image(type, pixels) || !out->close()) {
        // OpenImageIO's message says that a write failed, not why; errno still holds the
        // reason of the failed write(2). Only the reasons a write can have are named (a full
        // disk or quota, a file size limit, an I/O error, a read-only file system), so that a
        // stale errno of something else never misleads.
        const int err = errno;
        std::string message = out->geterror();
        if (err == ENOSPC || err == EDQUOT || err == EFBIG || err == EIO || err == EROFS)
            message += std::string(" (") + std::strerror(err) + ")";
        throw std::runtime_error(message);
    }
}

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

void writeAtomically(const fs::path& file, const std::function<void(const fs::path&)>& write) {
    checkNotAnInput(file, "the output");
    const fs::path tmp = temporaryPath(file);
    try {
        write(tmp);
        fs::rename(tmp, file);
    } catch (const std::bad_alloc&) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    } catch (const std::exception& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot write " + file.string() + ": " + e.what());
    }
}

float linearToSrgb(float v) {
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

void writeExr(const fs::path& file, const FrameChannels& frame) {
    const std::vector<const OutputChannel*> channels = channelsOf(frame);
    const Image& image = frame.image;
    const std::size_t n = channels.size();
    OIIO::ImageSpec spec(image.width, image.height, int(n), OIIO::TypeDesc::FLOAT);
    spec.channelnames.clear();
    for (const OutputChannel* c : channels) spec.channelnames.emplace_back(c->name);
    spec.alpha_channel = 3;
    spec.z_channel = 4;
    spec.attribute("compression", "zip");
    std::vector<float> pixels(image.color.size() * n);
    for (std::size_t i = 0; i < image.color.size(); ++i)
        for (std::size_t c = 0; c < n; ++c) pixels[i * n + c] = channels[c]->value(frame, i);
    writeAtomically(file, [&](const fs::path& tmp) {
        writeOiio(tmp, spec, OIIO::TypeDesc::FLOAT, pixels.data());
    });
}

void writePng(const fs::path& file, const Image& image) {
    OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    spec.alpha_channel = 3;
    // The values below are straight already; without this OpenImageIO's PNG writer takes them
    // for premultiplied ones and divides them by alpha again.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    std::vector<unsigned char> pixels(std::size_t(image.width) * image.height * 4);
    const auto quantize = [](float v) {
        return static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
    };
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        const glm::vec4& c = image.color[i];
        const float inv = c.a > 0.0f ? 1.0f / c.a : 0.0f;  // PNG stores straight alpha
        for (int k = 0; k < 3; ++k) pixels[i * 4 + k] = quantize(linearToSrgb(c[k] * inv));
        pixels[i * 4 + 3] = quantize(c.a);
    }
    writeAtomically(file, [&](const fs::path& tmp) {
        writeOiio(tmp, spec, OIIO::TypeDesc::UINT8, pixels.data());
    });
}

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

void writeTextFile(const fs::path& file, const std::string& text) {
    writeAtomically(file, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out) throw std::runtime_error(std::strerror(errno));
    });
}

fs::path normalPath(const fs::path& path) {
    const fs::path n = fs::absolute(path).lexically_normal();
    return n.has_filename() ? n : n.parent_path();
}

void checkWritableFile(const fs::path& file, const std::string& what,
                       const std::optional<fs::path>& madeLater) {
    std::error_code ec;
    if (file.empty() || !file.has_filename() || fs::is_directory(file, ec))
        throw InputError(what + " " + file.string() + ": expected a file name, not a folder");
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    if (madeLater && normalPath(folder) == normalPath(*madeLater)) return;
    if (!fs::is_directory(folder, ec) || access(folder.c_str(), W_OK | X_OK) != 0)
        throw InputError(what + " " + file.string() + ": the folder " + folder.string() +
                         " does not exist or cannot be written");
}

Image readExr(const fs::path& file) {
    ImageFile in(file);
    const OIIO::ImageSpec& spec = in.spec();
    const int n = spec.nchannels;
    std::vector<float> pixels(std::size_t(spec.width) * spec.height * n);
    if (!in.input().read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, pixels.data()))
        throw std::runtime_error("cannot read " + file.string() + ": " + in.input().geterror());
    Image image(spec.width, spec.height);
    const auto channel = [&](std::string_view name) {
        for (int c = 0; c < n; ++c)
            if (spec.channelnames[c] == name) return c;
        return -1;
    };
    if (channel("R") < 0 || channel("G") < 0 || channel("B") < 0 || channel("A") < 0)
        throw std::runtime_error(file.string() + " has no RGBA channels");
    // The image's channels of output_channels.h's table, by name; an AOV the file lacks keeps
    // the new image's value (depth 1, no transparent fragment).
    for (const OutputChannel& c : outputChannels()) {
        const int k = c.store ? channel(c.name) : -1;
        if (k < 0) continue;
        for (std::size_t i = 0; i < image.color.size(); ++i)
            c.store(image, i, pixels[i * std::size_t(n) + std::size_t(k)]);
    }
    return image;
}

std::vector<std::string> exrChannelNames(const fs::path& file) {
    const ImageFile in(file);
    return {in.spec().channelnames.begin(), in.spec().channelnames.end()};
}

std::vector<float> readExrChannel(const fs::path& file, std::string_view name) {
    ImageFile in(file);
    const OIIO::ImageSpec& spec = in.spec();
    for (int c = 0; c < spec.nchannels; ++c) {
        if (spec.channelnames[std::size_t(c)] != name) continue;
        std::vector<float> values(std::size_t(spec.width) * std::size_t(spec.height));
        if (!in.input().read_image(0, 0, c, c + 1, OIIO::TypeDesc::FLOAT, values.data()))
            throw std::runtime_error("cannot read " + file.string() + ": " + in.input().geterror());
        return values;
    }
    throw std::runtime_error(file.string() + " has no channel " + std::string(name));
}

}  // namespace oitref
