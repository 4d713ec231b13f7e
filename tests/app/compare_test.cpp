// The compare tool on synthetic images with known figures.
#include "app/exit_status.h"
#include "app/image_comparison.h"
#include "app/image_io.h"
#include "tests/support/input_refusal.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <random>
#include <vector>

namespace oitref {
namespace {

namespace fs = std::filesystem;

class CompareTest : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("oitref-compare-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(CompareTest, FiguresMatchTheKnownDifferences) {
    Image a(4, 2);
    for (glm::vec4& c : a.color) c = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    Image b = a;
    b.color[b.index(3, 1)].r += 0.25f;    // over any small tolerance
    b.color[b.index(0, 0)].g += 1.0e-6f;  // under it
    writeExr(dir_ / "a.exr", {a});
    writeExr(dir_ / "b.exr", {b});
    const ImageComparison c =
        compareImageFiles(dir_ / "a.exr", dir_ / "b.exr", {}, {}, dir_ / "diff.png");
    EXPECT_NEAR(c.maxAbs, 0.25, 1e-7);
    EXPECT_EQ(c.worstX, 3);
    EXPECT_EQ(c.worstY, 1);
    EXPECT_FLOAT_EQ(c.worstA.r, 0.5f);
    EXPECT_FLOAT_EQ(c.worstB.r, 0.75f);
    const double sum = 0.25 + 1e-6, sumSq = 0.0625 + 1e-12;
    EXPECT_NEAR(c.meanAbs, sum / 32.0, 1e-8);
    EXPECT_NEAR(c.rmse, std::sqrt(sumSq / 32.0), 1e-7);
    EXPECT_NEAR(c.psnr, 20.0 * std::log10(1.0 / std::sqrt(sumSq / 32.0)), 1e-3);
    EXPECT_EQ(c.pixelsOverTolerance, 1u);
    EXPECT_DOUBLE_EQ(c.shareOverTolerance, 1.0 / 8.0);
    auto in = OIIO::ImageInput::open((dir_ / "diff.png").string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().width, 4);
    EXPECT_EQ(in->spec().height, 2 + 26) << "the map, then the legend";
    EXPECT_EQ(in->spec().nchannels, 3);
    EXPECT_NE(in->spec().get_string_attribute("ImageDescription").find("0.25"), std::string::npos);
}

// Excluded (edge-ambiguous) pixels stay in the figures but neither count nor name the worst
// counted pixel; the share over 1/255 counts every pixel.
TEST_F(CompareTest, ExcludedPixelsAreNotTheWorstCountedOne) {
    Image a(4, 2);
    Image b = a;
    b.color[b.index(3, 1)].r = 0.5f;   // the largest error, excluded
    b.color[b.index(1, 0)].g = 0.1f;   // counted
    b.color[b.index(2, 0)].b = 1e-3f;  // under 1/255
    std::vector<std::uint8_t> exclude(8, 0);
    exclude[b.index(3, 1)] = 1;
    const ImageComparison c = compareImages(a, b, 1e-5, exclude);
    EXPECT_EQ(c.worstX, 3);
    EXPECT_EQ(c.worstY, 1);
    EXPECT_EQ(c.worstCountedX, 1);
    EXPECT_EQ(c.worstCountedY, 0);
    EXPECT_EQ(c.pixelsOverTolerance, 2u);
    EXPECT_DOUBLE_EQ(c.shareOver8Bit, 2.0 / 8.0);
}

TEST_F(CompareTest, IdenticalImagesAreWithinAnyTolerance) {
    Image a(3, 3);
    writeExr(dir_ / "a.exr", {a});
    CompareThresholds thresholds;
    thresholds.fail = 0.0;
    const ImageComparison c = compareImageFiles(dir_ / "a.exr", dir_ / "a.exr", thresholds);
    EXPECT_EQ(c.maxAbs, 0.0);
    EXPECT_EQ(c.pixelsOverTolerance, 0u);
}

TEST_F(CompareTest, BadInputIsAnInputError) {
    writeExr(dir_ / "a.exr", {Image(4, 2)});
    writeExr(dir_ / "b.exr", {Image(2, 4)});
    EXPECT_THROW(compareImageFiles(dir_ / "a.exr", dir_ / "b.exr", {}), InputError);
    EXPECT_TRUE(
        test::refusesInput([&] { compareImageFiles(dir_ / "a.exr", dir_ / "missing.exr", {}); }));
    std::ofstream(dir_ / "junk.exr") << "not an image";
    EXPECT_TRUE(
        test::refusesInput([&] { compareImageFiles(dir_ / "junk.exr", dir_ / "a.exr", {}); }));
}

}  // namespace
}  // namespace oitref
