// EXR and PNG writing through OpenImageIO (writeOiio, oiio_write.h, which heat maps use too),
// each via a temporary file and a rename (atomic_file.h), and reading EXRs back (image_io.h).
#include "image_io.h"

#include "atomic_file.h"
#include "oiio_write.h"
#include "output_channels.h"
#include "scenes/image_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace oitref {

namespace fs = std::filesystem;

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
