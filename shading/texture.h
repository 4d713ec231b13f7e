// Textures and samplers as the Vulkan specification defines them (chapter "Image Operations"):
// a texture is a mip chain of RGBA texels kept in their format (8-bit codes, UNORM or sRGB, or
// float32), a sampler is the filter, mipmap, wrap and level-of-detail state of VkSamplerCreateInfo,
// and sample() is OpImageSampleImplicitLod: the scale factor and LOD from the coordinates'
// derivatives, the level selection, the wrap, the texel conversion and the filter, each step
// beside the section it follows. It is for the rasterizer and the reference alike, called with
// the same derivatives so that both read the same texels (docs/pipeline.md "Texture sampling").
// Isotropic only: anisotropic filtering is out of scope.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace oitref {

// How a texture stores its texels: the VkFormat family it stands for.
enum class TexelFormat {
    Unorm8,   // VK_FORMAT_R8G8B8A8_UNORM: code / 255
    Srgb8,    // VK_FORMAT_R8G8B8A8_SRGB: RGB through the sRGB EOTF per texel, alpha UNORM
    Float32,  // VK_FORMAT_R32G32B32A32_SFLOAT: the value itself
};

// One texel of an 8-bit format as the specification converts it (Khronos Data Format
// Specification, "sRGB transfer functions": c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4,
// computed in double and rounded once to float).
float decodeUnorm8(std::uint8_t code);
float decodeSrgb8(std::uint8_t code);
// The 8-bit code nearest to a linear value (clamped to [0, 1]; NaN gives 0): what a GPU writes
// into an 8-bit target, used for the box-filtered mip levels.
std::uint8_t encodeUnorm8(double value);
std::uint8_t encodeSrgb8(double value);
// The 256 values decodeUnorm8 and decodeSrgb8 give, for a vector sampler's table lookups.
const float* unorm8Table();
const float* srgb8Table();

// A 2D texture: level 0 the image, then levels of max(1, floor(size / 2^l)) texels each way
// down to 1 x 1 (Vulkan "Image Mip Level Sizing"), RGBA per texel, row 0 at t = 0.
class Texture {
public:
    Texture() = default;
    // From 8-bit RGBA codes, row by row (width * height * 4); `mipmaps` builds the full chain
    // by the box filter of boxFilterLevel, otherwise the texture has its one level.
    static Texture fromCodes(int width, int height, TexelFormat format,
                             std::vector<std::uint8_t> codes, bool mipmaps);
    // From float RGBA values (Float32).
    static Texture fromFloats(int width, int height, std::vector<float> values, bool mipmaps);

    TexelFormat format() const { return format_; }
    int levels() const { return int(levels_.size()); }
    int width(int level) const { return levels_[std::size_t(level)].width; }
    int height(int level) const { return levels_[std::size_t(level)].height; }
    // Where level `level` starts among the texels of all levels, which lie one after another,
    // row by row: texel (i, j) of the level is texel levelStart(level) + j * width + i.
    std::size_t levelStart(int level) const { return levels_[std::size_t(level)].start; }
    // Every level's texels: for an 8-bit format one word per texel, its RGBA codes in memory
    // order (R the low byte: the words are the codes' bytes); for Float32 four floats per
    // texel. The vector sampler (texture_rows.h) gathers from them.
    const std::uint32_t* words() const { return words_.data(); }
    const float* values() const { return values_.data(); }
    std::size_t texels() const;
    // The texel (i, j) of `level` converted to RGBA float (Vulkan "Format Conversion"): i, j
    // within the level.
    glm::vec4 texel(int level, int i, int j) const;
    // The RGBA codes of `level`, row by row, for an 8-bit format (empty for Float32): what a
    // writer of the texture's file needs.
    std::span<const std::uint8_t> codes(int level) const;
    // Bytes its levels hold.
    std::size_t bytes() const;
    // The largest colour channel of level 0, converted: no sample exceeds it (every level is a
    // mean of level 0's texels, every filter a convex combination), which bounds what a
    // textured material can shade (radianceBound).
    float largestColor() const;

private:
    struct Level {
        int width = 0, height = 0;
        std::size_t start = 0;  // its first texel among all levels'
    };
    void buildMipChain();

    TexelFormat format_ = TexelFormat::Unorm8;
    std::vector<Level> levels_;
    std::vector<std::uint32_t> words_;  // Unorm8, Srgb8
    std::vector<float> values_;         // Float32
};

// The number of levels of a full chain for a width x height image: floor(log2(max)) + 1.
int fullMipLevels(int width, int height);

// VkFilter, VkSamplerMipmapMode, VkSamplerAddressMode (border colours aside).
enum class TexelFilter { Nearest, Linear };
enum class MipmapMode { Nearest, Linear };
enum class WrapMode { Repeat, MirroredRepeat, ClampToEdge };

std::string_view filterName(TexelFilter f);
std::string_view mipmapModeName(MipmapMode m);
std::string_view wrapModeName(WrapMode w);

// VkSamplerCreateInfo's filtering state. glTF's minification filters without mipmaps (NEAREST,
// LINEAR) are a sampler with maxLod 0.25, as the Vulkan specification says to emulate them
// (VkSamplerCreateInfo, "Note"): fromGltf does that mapping.
struct Sampler {
    TexelFilter magFilter = TexelFilter::Linear;
    TexelFilter minFilter = TexelFilter::Linear;
    MipmapMode mipmapMode = MipmapMode::Linear;
    WrapMode wrapU = WrapMode::Repeat, wrapV = WrapMode::Repeat;
    float lodBias = 0.0f;  // mipLodBias, within +-kMaxSamplerLodBias
    float minLod = 0.0f, maxLod = 1000.0f;

    // glTF 2.0's sampler: magFilter 9728 NEAREST / 9729 LINEAR, minFilter those or 9984-9987
    // (NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR,
    // LINEAR_MIPMAP_LINEAR), wrapS/wrapT 33071 CLAMP_TO_EDGE, 33648 MIRRORED_REPEAT, 10497
    // REPEAT; 0 where the document leaves one out (glTF: the implementation's choice; here
    // LINEAR, LINEAR_MIPMAP_LINEAR and REPEAT). Throws std::invalid_argument naming the key for
    // a value glTF does not define.
    static Sampler fromGltf(int magFilter, int minFilter, int wrapS, int wrapT);
};

// VkPhysicalDeviceLimits::maxSamplerLodBias: the largest the specification requires (2), the
// bias clamped to +- it as the LOD operation does.
inline constexpr float kMaxSamplerLodBias = 2.0f;

// The LOD of a sample (Vulkan "Scale Factor Operation" and "LOD Operation", isotropic): with
// the derivatives of (s, t) scaled to level 0's texels, rho_x = |d(u,v)/dx|, rho_y =
// |d(u,v)/dy|, lambda_base = log2(max(rho_x, rho_y)), lambda' = lambda_base + clamp(bias,
// -maxSamplerLodBias, maxSamplerLodBias), lambda = clamp(lambda', minLod, maxLod). Zero
// derivatives give lambda_base = -infinity, so lambda = minLod; a NaN derivative gives NaN,
// which level selection reads as level 0, magnified.
float sampleLod(const Texture& texture, const Sampler& sampler, glm::vec2 dUVdx, glm::vec2 dUVdy);

// The filtered RGBA at (s, t) for LOD lambda (Vulkan "Image Level(s) Selection", "Wrapping
// Operation", "Texel Filtering", "Texel Mipmap Filtering"): magFilter where lambda <= 0,
// minFilter otherwise; with mipmapMode Nearest the level ceil(d' + 0.5) - 1 (level 0 where
// lambda <= 0), with Linear the two levels floor(d') and the next, blended by frac(d'), where
// d' = clamp(lambda, 0, levels - 1). Texel coordinates u = s * width: Nearest takes
// floor(u), Linear floor(u - 0.5) and the next, weighted by frac(u - 0.5); the float
// weights of the specification's equations, not a GPU's 8-bit sub-texel steps. NaN or infinite
// coordinates give texel 0 of the level (the callers refuse such input before).
glm::vec4 sampleAtLod(const Texture& texture, const Sampler& sampler, glm::vec2 st, float lambda);

// Both: OpImageSampleImplicitLod with the quad's derivatives.
inline glm::vec4 sample(const Texture& texture, const Sampler& sampler, glm::vec2 st,
                        glm::vec2 dSTdx, glm::vec2 dSTdy) {
    return sampleAtLod(texture, sampler, st, sampleLod(texture, sampler, dSTdx, dSTdy));
}

}  // namespace oitref
