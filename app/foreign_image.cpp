// Reading another program's image into linear premultiplied RGBA with the interval each value's
// encoding stands for (foreign_image.h): OpenImageIO reads the stored values and decodes sRGB;
// this file picks the channels, the conventions and the quantization step.
#include "foreign_image.h"

#include "exit_status.h"
#include "printf.h"
#include "scenes/image_file.h"
#include "scenes/quiet_stderr.h"

#include "scenes/memory_budget.h"

#include <OpenImageIO/color.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace oitref {

namespace fs = std::filesystem;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

int channelIndex(const OIIO::ImageSpec& spec, std::string_view name) {
    for (int c = 0; c < spec.nchannels; ++c)
        if (spec.channelnames[std::size_t(c)] == name) return c;
    return -1;
}

std::string channelList(const OIIO::ImageSpec& spec) {
    std::string names;
    for (const std::string& n : spec.channelnames) names += (names.empty() ? "" : ",") + n;
    return names;
}

// What the file says its colour space is; nullopt when it names one that is neither.
std::optional<InputColorSpace> colorSpaceOfFile(const OIIO::ImageSpec& spec, std::string& name) {
    name = spec.get_string_attribute("oiio:ColorSpace");
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (lower.empty())  // integer data is display-referred by custom, float data linear
        return spec.format.is_floating_point() ? InputColorSpace::Linear : InputColorSpace::Srgb;
    if (lower.find("srgb") != std::string::npos) return InputColorSpace::Srgb;
    if (lower.find("linear") != std::string::npos) return InputColorSpace::Linear;
    return std::nullopt;
}

// Half a unit in the last place of `v` as a binary16 value (the spacing of halfs around it).
float halfHalfUlp(float v) {
    const float a = std::abs(v);
    if (!(a >= 0x1p-14f)) return 0x1p-25f;  // subnormal halfs are 2^-24 apart
    return std::ldexp(1.0f, std::ilogb(a) - 11);
}

// The frame an image covers: its display window, where the file has one (OpenEXR), else its
// data window. Throws InputError for data outside the frame.
struct Frame {
    int width, height;
    int dx, dy;  // where the data window's first pixel lies in the frame
};
Frame frameOf(const OIIO::ImageSpec& spec, const fs::path& file) {
    if (spec.full_width < 1 || spec.full_height < 1) return {spec.width, spec.height, 0, 0};
    const Frame f{spec.full_width, spec.full_height, spec.x - spec.full_x, spec.y - spec.full_y};
    if (f.dx < 0 || f.dy < 0 || f.dx + spec.width > f.width || f.dy + spec.height > f.height)
        throw InputError(strprintf("%s: its data window (%d,%d) %dx%d reaches outside its display "
                                   "window (%d,%d) %dx%d, the frame oitref compares",
                                   file.c_str(), spec.x, spec.y, spec.width, spec.height,
                                   spec.full_x, spec.full_y, spec.full_width, spec.full_height));
    return f;
}

// Rows of the data window moved to their place in the frame, the rest `outside`.
template <class T>
void placeInFrame(std::vector<T>& rows, const Frame& f, int width, int height, const T& outside) {
    if (rows.empty() || (f.width == width && f.height == height)) return;
    std::vector<T> framed(std::size_t(f.width) * std::size_t(f.height), outside);
    for (int y = 0; y < height; ++y)
        std::copy_n(rows.begin() + std::ptrdiff_t(y) * width, width,
                    framed.begin() + std::ptrdiff_t(y + f.dy) * f.width + f.dx);
    rows = std::move(framed);
}

}  // namespace

std::optional<InputColorSpace> parseInputColorSpace(std::string_view text) {
    if (text == "srgb") return InputColorSpace::Srgb;
    if (text == "linear") return InputColorSpace::Linear;
    return std::nullopt;
}

std::optional<InputAlpha> parseInputAlpha(std::string_view text) {
    if (text == "straight") return InputAlpha::Straight;
    if (text == "premultiplied") return InputAlpha::Premultiplied;
    return std::nullopt;
}

std::pair<int, int> foreignImageSize(const fs::path& file) {
    const QuietStderr quiet;
    const ImageFile in(file);
    const Frame f = frameOf(in.spec(), file);
    return {f.width, f.height};
}

ForeignImage readForeignImage(const fs::path& file, const ForeignImageOptions& options) {
    // Unassociated alpha is read as stored: OpenImageIO would otherwise multiply a PNG's
    // sRGB-encoded values by alpha, which is not premultiplication in linear light.
    OIIO::ImageSpec hint;
    hint.attribute("oiio:UnassociatedAlpha", 1);
    std::optional<QuietStderr> quiet(std::in_place);
    auto in = std::make_unique<ImageFile>(file, &hint);
    const OIIO::ImageSpec spec = in->spec();
    const Frame frame = frameOf(spec, file);
    if (spec.deep)
        throw InputError(file.string() + ": a deep image; compare reads flat images (flatten it "
                                         "with oiiotool --flatten)");
    const int r = channelIndex(spec, "R"), g = channelIndex(spec, "G"), b = channelIndex(spec, "B");
    const int a = channelIndex(spec, "A");
    if (r < 0 || g < 0 || b < 0)
        throw InputError(file.string() + ": no R, G and B channels (it has " + channelList(spec) +
                         ")");
    const int n = spec.nchannels;
    const std::size_t pixels = std::size_t(spec.width) * std::size_t(spec.height);
    // The stored values, then value, low and high per pixel of the frame (and the mask).
    const std::uint64_t bytes = std::uint64_t(pixels) * (std::uint64_t(n) * 4) +
                                std::uint64_t(frame.width) * std::uint64_t(frame.height) * 49;
    if (bytes > memoryAvailable())
        throw InputError(strprintf("%s: %dx%d with %d channels needs %llu MiB to compare, more "
                                   "than the %llu MiB this run may use",
                                   file.c_str(), frame.width, frame.height, n,
                                   (unsigned long long)(bytes >> 20),
                                   (unsigned long long)(memoryAvailable() >> 20)));
    std::vector<float> raw(pixels * std::size_t(n));
    if (!in->input().read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, raw.data()))
        throw InputError(file.string() + ": cannot read its pixels (truncated or damaged?): " +
                         oneLine(in->input().geterror()));
    in.reset();
    quiet.reset();

    ForeignImage image;
    image.file = file;
    image.width = frame.width;
    image.height = frame.height;
    image.hasAlpha = a >= 0;
    std::string fileSpace;
    const std::optional<InputColorSpace> fromFile = colorSpaceOfFile(spec, fileSpace);
    if (!options.colorSpace && !fromFile)
        throw InputError(file.string() + ": its colour space '" + fileSpace +
                         "' is neither sRGB nor linear; say which with --input-colorspace");
    const InputColorSpace space = options.colorSpace ? *options.colorSpace : *fromFile;
    const InputAlpha alpha = options.alpha.value_or(
        spec.get_int_attribute("oiio:UnassociatedAlpha", 0) != 0 ? InputAlpha::Straight
                                                                 : InputAlpha::Premultiplied);

    // Per channel, the stored value and, for quantized data, the ends of its code's step.
    const bool integer = !spec.format.is_floating_point();
    const bool half = spec.format == OIIO::TypeDesc::HALF;
    const int bits = spec.get_int_attribute("oiio:BitsPerSample", int(spec.format.size()) * 8);
    const double maxCode = integer ? std::ldexp(1.0, std::clamp(bits, 1, 32)) - 1.0 : 0.0;
    image.quantized = integer || half;
    struct Stored {
        float v, lo, hi;
    };
    const auto stored = [&](float v) -> Stored {
        if (integer) {
            const double code = std::round(double(v) * maxCode);
            return {v, float(std::max(0.0, (code - 0.5) / maxCode)),
                    code >= maxCode ? kInf : float((code + 0.5) / maxCode)};
        }
        // An infinity (or a half beyond 65504, stored as one) stands for itself.
        if (half && std::isfinite(v)) return {v, v - halfHalfUlp(v), v + halfHalfUlp(v)};
        return {v, v, v};
    };
    const bool srgb = space == InputColorSpace::Srgb;
    const bool straight = alpha == InputAlpha::Straight || !image.hasAlpha;
    // OpenImageIO's scalar decoding (powf); its SIMD colorconvert uses a fast pow that is off by
    // up to 1.4e-5 relative, as much as a 16-bit code's step.
    const auto decode = [&](float e) { return srgb ? OIIO::sRGB_to_linear(e) : e; };
    // Decoding and premultiplying round; the ends of a quantized step are widened by 2^-20
    // relative so that a value on the edge of a step stays inside it. Linear premultiplied
    // values are taken as stored, with nothing to round.
    const bool computed = srgb || (straight && image.hasAlpha);
    const auto widen = [&](float& lo, float& hi) {
        if (!image.quantized || !computed) return;
        lo -= std::abs(lo) * 0x1p-20f;
        hi += std::abs(hi) * 0x1p-20f;
    };
    image.value.resize(pixels);
    image.low.resize(pixels);
    image.high.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        const float* p = &raw[i * std::size_t(n)];
        const Stored al = a >= 0 ? stored(p[a]) : Stored{1.0f, 1.0f, 1.0f};
        // A surface covers at most all of the pixel: alpha's top code stands for up to 1.
        const float alHi = std::min(al.hi, 1.0f);
        glm::vec4& v = image.value[i];
        glm::vec4& lo = image.low[i];
        glm::vec4& hi = image.high[i];
        for (int c = 0; c < 3; ++c) {
            const Stored e = stored(p[c == 0 ? r : c == 1 ? g : b]);
            if (straight) {  // sRGB's decoding rises, so a step's ends stay its ends
                v[c] = decode(e.v) * al.v;
                lo[c] = decode(e.lo) * al.lo;
                hi[c] = std::isinf(e.hi) ? kInf : decode(e.hi) * alHi;
            } else {
                // Premultiplied: the stored value encodes the premultiplied colour, as an sRGB
                // render target under premultiplied blending stores it (the blend is linear,
                // the store encodes), and as OpenImageIO converts associated alpha.
                v[c] = decode(e.v);
                lo[c] = decode(e.lo);
                hi[c] = std::isinf(e.hi) ? kInf : decode(e.hi);
            }
            widen(lo[c], hi[c]);
        }
        v.a = al.v;
        lo.a = al.lo;
        hi.a = al.hi;
    }
    if (const int m = channelIndex(spec, "edgeAmbiguous"); m >= 0) {
        image.edgeAmbiguous.resize(pixels);
        for (std::size_t i = 0; i < pixels; ++i)
            image.edgeAmbiguous[i] = raw[i * std::size_t(n) + std::size_t(m)] > 0.5f;
    }
    // Outside the data window a file holds nothing: transparent black, exactly (OpenEXR's
    // convention); the colour of an image without alpha is black there.
    const glm::vec4 empty(0.0f, 0.0f, 0.0f, image.hasAlpha ? 0.0f : 1.0f);
    for (std::vector<glm::vec4>* rows : {&image.value, &image.low, &image.high})
        placeInFrame(*rows, frame, spec.width, spec.height, empty);
    placeInFrame(image.edgeAmbiguous, frame, spec.width, spec.height, std::uint8_t(0));
    if (options.flipY) {
        const auto flip = [&](auto& rows) {
            if (rows.empty()) return;
            for (int y = 0; y < image.height / 2; ++y)
                std::swap_ranges(rows.begin() + std::ptrdiff_t(y) * image.width,
                                 rows.begin() + std::ptrdiff_t(y + 1) * image.width,
                                 rows.begin() + std::ptrdiff_t(image.height - 1 - y) * image.width);
        };
        flip(image.value);
        flip(image.low);
        flip(image.high);
        flip(image.edgeAmbiguous);
    }

    const auto from = [](bool overridden) { return overridden ? "given" : "from the file"; };
    const std::string depth = integer ? strprintf("%d-bit", bits) : half ? "half" : "float";
    const std::string alphaText =
        !image.hasAlpha ? std::string("no alpha channel: colour only")
                        : strprintf("%s alpha (%s)", straight ? "straight" : "premultiplied",
                                    from(options.alpha.has_value()));
    image.encoding = strprintf("%s %s (%s), %s", depth.c_str(), srgb ? "sRGB" : "linear",
                               from(options.colorSpace.has_value()), alphaText.c_str());
    if (options.flipY) image.encoding += ", rows flipped";
    if (frame.width != spec.width || frame.height != spec.height)
        image.encoding += strprintf(", data window %dx%d at (%d,%d) of the frame", spec.width,
                                    spec.height, frame.dx, frame.dy);
    return image;
}

}  // namespace oitref
