// The legend font: glyph pixels, clipping at the image border, and the heat map's legend labels.
#include "app/bitmap_font.h"
#include "app/heat_map.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace oitref {
namespace {

// The pixels of an RGB8 image whose red channel is not 0, as rows of '#' and '.'.
std::vector<std::string> picture(const std::vector<unsigned char>& rgb, int width, int x0, int y0,
                                 int w, int h) {
    std::vector<std::string> rows;
    for (int y = y0; y < y0 + h; ++y) {
        std::string row;
        for (int x = x0; x < x0 + w; ++x) row += rgb[(std::size_t(y) * width + x) * 3] ? '#' : '.';
        rows.push_back(row);
    }
    return rows;
}

TEST(BitmapFont, DrawsTheGlyphsSideBySideAndClipsAtTheBorder) {
    const int w = 13, h = 9;
    std::vector<unsigned char> rgb(std::size_t(w) * h * 3, 0);
    EXPECT_EQ(textWidth("1."), 11);
    drawText(rgb, w, h, 1, 1, "1.", 200);
    const std::vector<std::string> expected = {".............", "...#.........", "..##.........",
                                               "...#.........", "...#.........", "...#.........",
                                               "...#....##...", "..###...##...", "............."};
    EXPECT_EQ(picture(rgb, w, 0, 0, w, h), expected);
    EXPECT_EQ(rgb[(std::size_t(1) * w + 3) * 3 + 2], 200) << "all three channels";

    std::vector<unsigned char> small(3 * 3 * 3, 0);
    drawText(small, 3, 3, -2, -4, "8", 255);  // only the glyph's lower right corner lands inside
    EXPECT_EQ(picture(small, 3, 0, 0, 3, 3), (std::vector<std::string>{"..#", "..#", "##."}));
    EXPECT_THROW(drawText(small, 3, 3, 0, 0, "x", 255), std::invalid_argument);
}

TEST(BitmapFont, HeatMapLegendShowsZeroTheMiddleAndTheMaximum) {
    const std::filesystem::path file =
        std::filesystem::path(testing::TempDir()) / "oitref-legend-test.png";
    const int w = 64, h = 4;
    writeHeatMapPng(file, w, h, std::vector<float>(std::size_t(w) * h, 1.0f), 8.0f);
    auto in = OIIO::ImageInput::open(file.string());
    ASSERT_TRUE(in);
    ASSERT_EQ(in->spec().height, h + 26);
    std::vector<unsigned char> rgb(std::size_t(w) * (h + 26) * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data()));
    // The same labels drawn on black where the legend puts them: "0" at the left, "4" centred,
    // "8" right-aligned, on the rows below the ramp.
    const int textTop = h + 4 + 12 + 2;
    std::vector<unsigned char> expected(rgb.size(), 0);
    drawText(expected, w, h + 26, 0, textTop, "0", 255);
    drawText(expected, w, h + 26, (w - textWidth("4")) / 2, textTop, "4", 255);
    drawText(expected, w, h + 26, w - textWidth("8"), textTop, "8", 255);
    EXPECT_EQ(picture(rgb, w, 0, textTop - 1, w, 9), picture(expected, w, 0, textTop - 1, w, 9));
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace oitref
