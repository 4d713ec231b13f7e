// Reading a texture's image file into a Texture (texture_file.h).
#include "texture_file.h"

#include "image_file.h"
#include "input_file.h"
#include "memory_budget.h"
#include "quiet_stderr.h"
#include "scene_error.h"

#include <cmath>
#include <string>
#include <vector>

namespace oitref {

namespace {

// The sRGB EOTF of one float channel (Khronos Data Format Specification, "sRGB transfer
// functions"), in double and rounded once, as decodeSrgb8 does for codes.
float srgbToLinear(float c) {
    const double v = c;
    return float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

// Channels 0 ... n - 1 of each texel as RGBA: grey, grey and alpha, RGB, RGBA.
template <class T>
std::vector<T> toRgba(const std::vector<T>& in, int n, std::size_t texels, T one) {
    std::vector<T> out(texels * 4);
    for (std::size_t i = 0; i < texels; ++i) {
        const T* c = &in[i * std::size_t(n)];
        T* o = &out[i * 4];
        o[0] = c[0];
        o[1] = n >= 3 ? c[1] : c[0];
        o[2] = n >= 3 ? c[2] : c[0];
        o[3] = n == 2 ? c[1] : (n == 4 ? c[3] : one);
    }
    return out;
}

}  // namespace

void chargeTextureMemory(std::uint64_t& total, const Texture& t, const std::string& name) {
    total += t.bytes();
    if (total > memoryAvailable() / 2)
        throw SceneError(name + ": the scene's textures up to this one hold " +
                         std::to_string(total >> 20) + " MiB, more than half the memory budget (" +
                         std::to_string(memoryAvailable() >> 20) +
                         " MiB, docs/security.md \"Within the memory budget\")");
}

std::shared_ptr<const Texture> readTextureFile(const std::filesystem::path& file,
                                               std::optional<TextureEncoding> given, bool mipmaps) {
    return readTextureImage(readInputFile(file, "image file"), file.string(), given, mipmaps);
}

std::shared_ptr<const Texture> readTextureImage(std::string image, const std::string& name,
                                                std::optional<TextureEncoding> given,
                                                bool mipmaps) {
    const QuietStderr quiet;
    OIIO::ImageSpec hint;
    hint.attribute("oiio:UnassociatedAlpha", 1);
    ImageFile in(std::move(image), name, &hint);
    const OIIO::ImageSpec& spec = in.spec();
    const int n = spec.nchannels;
    if (n < 1 || n > 4)
        throw SceneError(name + ": " + std::to_string(n) +
                         " channels; a texture has 1 (grey), 2 (grey, alpha), 3 (RGB) or 4 (RGBA)");
    const bool codes = spec.format == OIIO::TypeDesc::UINT8;
    const bool floating = spec.format.is_floating_point();
    const TextureEncoding encoding = given      ? *given
                                     : floating ? TextureEncoding::Linear
                                                : TextureEncoding::Srgb;
    // OpenImageIO honours the hint for formats that store straight alpha (PNG, most TIFFs) and
    // says so in the spec; the others (OpenEXR) hold premultiplied colour.
    const bool premultiplied =
        (n == 2 || n == 4) && spec.get_int_attribute("oiio:UnassociatedAlpha", 0) == 0;
    const std::size_t texels = std::size_t(spec.width) * std::size_t(spec.height);
    // The decoded level 0 and the chain (at most a third more), in the texel's storage.
    const std::uint64_t bytes = std::uint64_t(texels) * 4 * (codes ? 1 : 4) * (mipmaps ? 4 : 3) / 3;
    if (bytes > memoryAvailable() / 2)
        throw SceneError(name + ": its " + std::to_string(spec.width) + "x" +
                         std::to_string(spec.height) + " texels need " +
                         std::to_string(bytes >> 20) + " MiB, more than half the memory budget (" +
                         std::to_string(memoryAvailable() >> 20) +
                         " MiB, docs/security.md \"Within the memory budget\")");
    const auto readPixels = [&](OIIO::TypeDesc type, void* data) {
        if (!in.input().read_image(0, 0, 0, n, type, data))
            throw SceneError(name + ": cannot read its pixels (truncated or damaged?): " +
                             oneLine(in.input().geterror()));
    };
    if (codes) {
        std::vector<std::uint8_t> pixels(texels * std::size_t(n));
        readPixels(OIIO::TypeDesc::UINT8, pixels.data());
        return std::make_shared<const Texture>(Texture::fromCodes(
            spec.width, spec.height,
            encoding == TextureEncoding::Srgb ? TexelFormat::Srgb8 : TexelFormat::Unorm8,
            toRgba<std::uint8_t>(pixels, n, texels, 255), mipmaps));
    }
    std::vector<float> pixels(texels * std::size_t(n));
    readPixels(OIIO::TypeDesc::FLOAT, pixels.data());
    std::vector<float> rgba = toRgba<float>(pixels, n, texels, 1.0f);
    for (std::size_t t = 0; t < texels; ++t) {
        float* c = &rgba[t * 4];
        const bool colour = std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]) &&
                            c[0] >= 0.0f && c[1] >= 0.0f && c[2] >= 0.0f;
        if (!colour || !(c[3] >= 0.0f && c[3] <= 1.0f))
            throw SceneError(name + ": texel (" + std::to_string(t % spec.width) + ", " +
                             std::to_string(t / spec.width) + ") has " +
                             (colour ? "an alpha outside [0, 1]"
                                     : "a colour that is negative or not a finite number"));
        if (premultiplied && c[3] > 0.0f)
            for (int k = 0; k < 3; ++k) c[k] /= c[3];
        if (encoding == TextureEncoding::Srgb)
            for (int k = 0; k < 3; ++k) c[k] = srgbToLinear(c[k]);
    }
    return std::make_shared<const Texture>(
        Texture::fromFloats(spec.width, spec.height, std::move(rgba), mipmaps));
}

}  // namespace oitref
