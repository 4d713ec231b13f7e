// Deep images (deep_image.h): the ground truth's surfaces as samples, OpenEXR deep scanline
// files written and read through OpenImageIO's DeepData, and the exact composite of a deep image.
#include "deep_image.h"

#include "atomic_file.h"
#include "exit_status.h"
#include "printf.h"
#include "scenes/image_file.h"
#include "scenes/quiet_stderr.h"

#include "oit/strategy.h"
#include "raster/mesh.h"
#include "reference/reference_renderer.h"

#include <OpenImageIO/deepdata.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace oitref {

namespace fs = std::filesystem;

namespace {

// The channels oitref writes, in this order.
enum Channel { kR, kG, kB, kA, kZ, kZBack, kDraw, kPrimitive, kObject, kChannels };
constexpr std::array<const char*, kChannels> kNames = {
    "R", "G", "B", "A", "Z", "ZBack", "drawIndex", "primitiveId", "objectId"};

// Beyond every window depth: where the background sample lies.
constexpr float kBackgroundDepth = 2.0f;

}  // namespace

DeepImage referenceDeepImage(const ReferenceResult& truth, const std::vector<Draw>& draws,
                             const glm::vec4& background) {
    DeepFrame frame;
    frame.pixels.resize(truth.surfaces.size());
    for (std::size_t i = 0; i < truth.surfaces.size(); ++i)
        for (const ReferenceSurface& s : truth.surfaces[i])
            frame.pixels[i].push_back({s.premultiplied, s.key.depth, s.key.drawIndex,
                                       s.key.primitiveIndex, draws.at(s.key.drawIndex).objectId});
    return deepImageOf(frame, truth.image.width, truth.image.height, background);
}

DeepImage deepImageOf(const DeepFrame& frame, int width, int height, const glm::vec4& background) {
    DeepImage deep;
    deep.width = width;
    deep.height = height;
    deep.hasDrawIds = deep.hasObjectIds = true;
    const bool withBackground = background != glm::vec4(0.0f);
    for (const std::vector<DeepFragment>& px : frame.pixels) {
        deep.first.push_back(std::uint32_t(deep.samples.size()));
        for (const DeepFragment& f : px) {
            DeepSample d;
            d.color = f.premultiplied;
            d.z = d.zBack = f.depth;
            d.drawIndex = f.drawIndex;
            d.primitiveId = f.primitiveIndex;
            d.objectId = f.objectId;
            deep.samples.push_back(d);
        }
        if (withBackground) {
            DeepSample b;
            b.color = background;
            b.z = b.zBack = kBackgroundDepth;
            deep.samples.push_back(b);
        }
    }
    deep.first.push_back(std::uint32_t(deep.samples.size()));
    return deep;
}

void writeDeepExr(const fs::path& file, const DeepImage& image) {
    OIIO::ImageSpec spec(image.width, image.height, kChannels, OIIO::TypeDesc::FLOAT);
    spec.deep = true;
    spec.channelnames.assign(kNames.begin(), kNames.end());
    spec.channelformats.assign(kChannels, OIIO::TypeDesc::FLOAT);
    for (int c = kDraw; c < kChannels; ++c)
        spec.channelformats[std::size_t(c)] = OIIO::TypeDesc::UINT;
    spec.alpha_channel = kA;
    spec.z_channel = kZ;
    spec.attribute("compression", "zips");  // deep files take none, rle, zips or zip
    spec.attribute("DateTime", "");         // no time stamp: the same run, the same bytes
    OIIO::DeepData data;
    data.init(spec);
    for (std::size_t i = 0; i < image.pixels(); ++i)
        data.set_samples(std::int64_t(i), int(image.at(i).size()));
    for (std::size_t i = 0; i < image.pixels(); ++i) {
        const std::span<const DeepSample> px = image.at(i);
        for (int s = 0; s < int(px.size()); ++s) {
            const DeepSample& d = px[std::size_t(s)];
            const auto p = std::int64_t(i);
            for (int c = 0; c < 4; ++c) data.set_deep_value(p, c, s, d.color[c]);
            data.set_deep_value(p, kZ, s, d.z);
            data.set_deep_value(p, kZBack, s, d.zBack);
            data.set_deep_value(p, kDraw, s, d.drawIndex);
            data.set_deep_value(p, kPrimitive, s, d.primitiveId);
            data.set_deep_value(p, kObject, s, d.objectId);
        }
    }
    writeAtomically(file, [&](const fs::path& tmp) {
        auto out = OIIO::ImageOutput::create(tmp.string());
        if (!out) throw std::runtime_error("no image writer: " + OIIO::geterror());
        if (!out->supports("deepdata")) throw std::runtime_error("the format has no deep images");
        if (!out->open(tmp.string(), spec) || !out->write_deep_image(data) || !out->close())
            throw std::runtime_error(out->geterror());
    });
}

bool isDeepImage(const fs::path& file) {
    const QuietStderr quiet;
    return ImageFile(file).spec().deep;
}

DeepImage readDeepExr(const fs::path& file) {
    const QuietStderr quiet;
    ImageFile in(file);
    const OIIO::ImageSpec spec = in.spec();
    if (!spec.deep) throw InputError(file.string() + ": not a deep image");
    if (spec.full_width > 0 && (spec.x != spec.full_x || spec.y != spec.full_y ||
                                spec.width != spec.full_width || spec.height != spec.full_height))
        throw InputError(strprintf("%s: its data window (%d,%d) %dx%d is not its display window "
                                   "(%d,%d) %dx%d: oitref reads deep images of the whole frame",
                                   file.c_str(), spec.x, spec.y, spec.width, spec.height,
                                   spec.full_x, spec.full_y, spec.full_width, spec.full_height));
    std::array<int, kChannels> at{};
    for (int c = 0; c < kChannels; ++c) {
        at[std::size_t(c)] = -1;
        for (int k = 0; k < spec.nchannels; ++k)
            if (spec.channelnames[std::size_t(k)] == kNames[std::size_t(c)]) at[std::size_t(c)] = k;
    }
    for (const int c : {kR, kG, kB, kA, kZ})
        if (at[std::size_t(c)] < 0)
            throw InputError(file.string() + ": a deep image without the channel " +
                             kNames[std::size_t(c)]);
    OIIO::DeepData data;
    if (!in.input().read_native_deep_image(0, 0, data))
        throw InputError(file.string() + ": cannot read its samples (truncated or damaged?): " +
                         oneLine(in.input().geterror()));
    DeepImage image;
    image.file = file;
    image.width = spec.width;
    image.height = spec.height;
    image.hasDrawIds = at[kDraw] >= 0 && at[kPrimitive] >= 0;
    image.hasObjectIds = at[kObject] >= 0 && at[kPrimitive] >= 0;
    const auto id = [&](std::int64_t p, int channel, int s) {
        const int c = at[std::size_t(channel)];
        if (c < 0) return DeepSample::kNoId;
        if (data.channeltype(c) == OIIO::TypeDesc::UINT) return data.deep_value_uint(p, c, s);
        // Ids written as floats by some renderers: the integer they hold, -1 for none. A
        // fraction is not an id (oiiotool --ch turns uint ids into normalised floats).
        const float v = data.deep_value(p, c, s);
        if (v == -1.0f) return DeepSample::kNoId;
        if (!(v >= 0.0f && v < 0x1p32f && v == std::floor(v)))
            throw InputError(strprintf("%s: pixel %lld, sample %d: %s %g is not an id (an "
                                       "integer >= 0, or -1 for none)",
                                       file.c_str(), (long long)p, s, kNames[std::size_t(channel)],
                                       double(v)));
        return std::uint32_t(v);
    };
    image.first.reserve(image.pixels() + 1);
    for (std::size_t i = 0; i < image.pixels(); ++i) {
        image.first.push_back(std::uint32_t(image.samples.size()));
        const auto p = std::int64_t(i);
        for (int s = 0; s < data.samples(p); ++s) {
            DeepSample d;
            for (int c = 0; c < 4; ++c) d.color[c] = data.deep_value(p, at[std::size_t(c)], s);
            d.z = data.deep_value(p, at[kZ], s);
            d.zBack = at[kZBack] >= 0 ? data.deep_value(p, at[kZBack], s) : d.z;
            d.drawIndex = id(p, kDraw, s);
            d.primitiveId = id(p, kPrimitive, s);
            d.objectId = id(p, kObject, s);
            image.samples.push_back(d);
        }
    }
    image.first.push_back(std::uint32_t(image.samples.size()));
    return image;
}

Image compositeDeep(const DeepImage& deep) {
    Image image(deep.width, deep.height);
    for (std::size_t i = 0; i < deep.pixels(); ++i) {
        const std::span<const DeepSample> px = deep.at(i);
        glm::dvec4 color(0.0);
        double transmittance = 1.0;
        std::uint32_t inFront = 0;
        for (std::size_t s = 0; s < px.size(); ++s) {
            const DeepSample& d = px[s];
            const auto where = [&] {
                return strprintf("%s: pixel %zu,%zu, sample %zu", deep.file.c_str(),
                                 i % std::size_t(deep.width), i / std::size_t(deep.width), s);
            };
            if (!(d.z <= d.zBack)) throw InputError(where() + ": Z > ZBack (or not a number)");
            if (!allFinite(d.color) || !(d.color.a >= 0.0f && d.color.a <= 1.0f))
                throw InputError(where() + ": colour not finite, or alpha outside [0, 1]");
            if (s > 0 && d.z < px[s - 1].z)
                throw InputError(where() +
                                 ": out of order (its Z is less than the previous one's)");
            if (s > 0 && d.z < px[s - 1].zBack)
                throw InputError(where() + ": overlaps the previous sample (volumes are not "
                                           "split; oitref composites surfaces)");
            if (transmittance == 0.0) continue;
            color += transmittance * glm::dvec4(d.color);
            if (d.color.a >= 1.0f) {
                transmittance = 0.0;
                image.depth[i] = d.z;
                image.transparentCount[i] = inFront;
            } else {
                transmittance *= 1.0 - double(d.color.a);
                ++inFront;
            }
        }
        if (transmittance != 0.0) image.transparentCount[i] = inFront;
        image.color[i] = glm::vec4(color);
    }
    return image;
}

}  // namespace oitref
