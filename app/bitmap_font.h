// A 5x7 pixel font for the numbers on heat-map legends: digits, '.', '-', '+', 'e' and space,
// enough for printf's %g. Built in, so that a legend looks the same on every machine and needs
// no font package.
#pragma once

#include <span>
#include <string_view>

namespace oitref {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = kGlyphWidth + 1;

// Width in pixels of `text` drawn by drawText.
int textWidth(std::string_view text);

// Draws `text` with its top-left corner at (x, y) into an RGB8 image of width × height pixels,
// setting the glyphs' pixels to `value` in all three channels and clipping at the borders.
// Throws std::invalid_argument on a character the font lacks.
void drawText(std::span<unsigned char> rgb, int width, int height, int x, int y,
              std::string_view text, unsigned char value);

}  // namespace oitref
