// The legend font's 5x7 glyph bitmaps, and measuring and drawing text with them (bitmap_font.h).
#include "bitmap_font.h"

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace oitref {

namespace {

struct Glyph {
    char c;
    std::array<std::uint8_t, kGlyphHeight> rows;  // bit 4 is the leftmost pixel
};

constexpr std::array<Glyph, 15> kGlyphs{{
    {'0', {0b01110, 0b10001, 0b10011, 0b10101, 0b11001, 0b10001, 0b01110}},
    {'1', {0b00100, 0b01100, 0b00100, 0b00100, 0b00100, 0b00100, 0b01110}},
    {'2', {0b01110, 0b10001, 0b00001, 0b00010, 0b00100, 0b01000, 0b11111}},
    {'3', {0b11111, 0b00010, 0b00100, 0b00010, 0b00001, 0b10001, 0b01110}},
    {'4', {0b00010, 0b00110, 0b01010, 0b10010, 0b11111, 0b00010, 0b00010}},
    {'5', {0b11111, 0b10000, 0b11110, 0b00001, 0b00001, 0b10001, 0b01110}},
    {'6', {0b00110, 0b01000, 0b10000, 0b11110, 0b10001, 0b10001, 0b01110}},
    {'7', {0b11111, 0b00001, 0b00010, 0b00100, 0b01000, 0b01000, 0b01000}},
    {'8', {0b01110, 0b10001, 0b10001, 0b01110, 0b10001, 0b10001, 0b01110}},
    {'9', {0b01110, 0b10001, 0b10001, 0b01111, 0b00001, 0b00010, 0b01100}},
    {'.', {0b00000, 0b00000, 0b00000, 0b00000, 0b00000, 0b01100, 0b01100}},
    {'-', {0b00000, 0b00000, 0b00000, 0b11111, 0b00000, 0b00000, 0b00000}},
    {'+', {0b00000, 0b00100, 0b00100, 0b11111, 0b00100, 0b00100, 0b00000}},
    {'e', {0b00000, 0b00000, 0b01110, 0b10001, 0b11111, 0b10000, 0b01110}},
    {' ', {0, 0, 0, 0, 0, 0, 0}},
}};

const Glyph& glyphOf(char c) {
    for (const Glyph& g : kGlyphs)
        if (g.c == c) return g;
    throw std::invalid_argument(std::string("the legend font has no glyph for '") + c + "'");
}

}  // namespace

int textWidth(std::string_view text) {
    return text.empty() ? 0 : int(text.size()) * kGlyphAdvance - 1;
}

void drawText(std::span<unsigned char> rgb, int width, int height, int x, int y,
              std::string_view text, unsigned char value) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const Glyph& g = glyphOf(text[i]);
        const int left = x + int(i) * kGlyphAdvance;
        for (int row = 0; row < kGlyphHeight; ++row)
            for (int col = 0; col < kGlyphWidth; ++col) {
                const int px = left + col, py = y + row;
                if (!(g.rows[std::size_t(row)] >> (kGlyphWidth - 1 - col) & 1) || px < 0 ||
                    py < 0 || px >= width || py >= height)
                    continue;
                const std::size_t p = (std::size_t(py) * std::size_t(width) + std::size_t(px)) * 3;
                rgb[p] = rgb[p + 1] = rgb[p + 2] = value;
            }
    }
}

}  // namespace oitref
