// Textures the project writes itself, for the built-in scenes and the tests (docs/scene-format.md
// "Textures"): deterministic functions of their parameters, 8-bit sRGB codes with straight
// alpha, nothing downloaded.
#pragma once

#include "shading/texture.h"

#include <cstdint>
#include <memory>
#include <string_view>

namespace oitref {

enum class TexturePattern {
    Checker,  // cells x cells squares, white opaque and grey at alpha 1/4 (for tests)
    Smoke,    // a soft puff: alpha from a radial falloff times value noise, grey colour
    Leaf,     // an alpha-tested leaf: opaque green inside a pointed ellipse, alpha 0 outside
};

// The pattern's name in scene files ("checker", "smoke", "leaf"), and back (false if unknown).
std::string_view patternName(TexturePattern p);
bool patternFromName(std::string_view name, TexturePattern& p);

// A size x size texture of the pattern (size in 1 ... kMaxGeneratedTexture), with the full mip
// chain; `seed` varies the value noise (Smoke's alpha and shade, Leaf's shade); `cells` is the
// checker's count.
inline constexpr int kMaxGeneratedTexture = 4096;
std::shared_ptr<const Texture> generateTexture(TexturePattern pattern, int size, std::uint32_t seed,
                                               int cells = 8);

}  // namespace oitref
