// Reading a texture's image file (PNG, JPEG, TIFF, OpenEXR, through OpenImageIO) into a Texture,
// with the checks of every file oitref reads (scenes/image_file.h) and the memory budget
// (docs/scene-format.md "Textures").
#pragma once

#include "shading/material.h"
#include "shading/texture.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace oitref {

// How a file's colour channels are encoded: sRGB (glTF's base colour and emissive textures) or
// linear (glTF's metallic-roughness, and data).
enum class TextureEncoding { Srgb, Linear };

// Its name in scene files: "srgb", "linear".
inline std::string_view encodingName(TextureEncoding e) {
    return e == TextureEncoding::Srgb ? "srgb" : "linear";
}

// The encoding glTF 2.0 gives a material's texture ("Materials"): sRGB for the base colour and
// the emissive colour, linear for metallic-roughness.
inline TextureEncoding roleEncoding(TextureRole r) {
    return r == TextureRole::MetallicRoughness ? TextureEncoding::Linear : TextureEncoding::Srgb;
}

// The texel format an 8-bit texture of that encoding has (TexelFormat Srgb8, Unorm8).
inline TexelFormat encodedFormat(TextureEncoding e) {
    return e == TextureEncoding::Srgb ? TexelFormat::Srgb8 : TexelFormat::Unorm8;
}

// The texture of `file`. An 8-bit image keeps its codes (TexelFormat Srgb8 or Unorm8, decoded
// per texel when sampled, before filtering, as the Vulkan specification converts them); any
// other depth is read as float, and its sRGB colour decoded per texel at load. `encoding`
// left out is sRGB for an integer image and linear for a float one (OpenEXR, float TIFF). Alpha
// is straight (glTF's and PNG's convention): a file that stores premultiplied colour (OpenEXR)
// is divided by its alpha where alpha > 0. One channel is grey, two grey and alpha, three RGB;
// a missing alpha is 1. With `mipmaps`, the full chain by texture.h's box filter. Throws
// SceneError naming the file: missing, not an image oitref reads, damaged or truncated, more
// than four channels, a texel whose colour is negative or not finite or whose alpha lies
// outside [0, 1], or a chain larger than half the memory budget.
std::shared_ptr<const Texture> readTextureFile(const std::filesystem::path& file,
                                               std::optional<TextureEncoding> encoding,
                                               bool mipmaps);

// Adds `t`'s bytes to `total`, what one scene's textures hold so far. Throws SceneError
// naming `name` when together they come to more than half the memory budget: each texture is
// held to that alone, and a scene of many (or a glTF naming one file many times) to it too.
void chargeTextureMemory(std::uint64_t& total, const Texture& t, const std::string& name);

// The same for an image file's bytes held already (an image inside a glTF document), called
// `name` in messages.
std::shared_ptr<const Texture> readTextureImage(std::string bytes, const std::string& name,
                                                std::optional<TextureEncoding> encoding,
                                                bool mipmaps);

}  // namespace oitref
