// Images made elsewhere (app/foreign_image.h, image_comparison.h): oitref's own 8-bit PNGs
// compare clean against the EXRs they were made from and reach the same verdict against the
// ground truth; for random values in every encoding (8- and 16-bit sRGB with straight or
// premultiplied alpha, half floats), the interval a stored value stands for holds the value
// that was written, and a value one code off is seen; channels go by name, bottom-up files
// flip, thresholds and exclusions decide as idiff does, and bad files are refused.
#include "app/exit_status.h"
#include "app/foreign_image.h"
#include "app/image_comparison.h"
#include "app/image_io.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"
#include "tests/support/input_refusal.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <fstream>
#include <random>
#include <vector>

namespace oitref {
namespace {

namespace fs = std::filesystem;

class ForeignImageTest : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("oitref-foreign-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

// Writes `values` (4 interleaved channels unless `channels` says otherwise) through OpenImageIO.
void writeRaw(const fs::path& file, int w, int h, const std::vector<float>& values,
              OIIO::TypeDesc type, std::vector<std::string> names = {"R", "G", "B", "A"},
              bool unassociated = false) {
    OIIO::ImageSpec spec(w, h, int(names.size()), type);
    spec.channelnames = names;
    spec.alpha_channel = -1;
    for (int c = 0; c < int(names.size()); ++c)
        if (names[std::size_t(c)] == "A") spec.alpha_channel = c;
    if (unassociated) spec.attribute("oiio:UnassociatedAlpha", 1);
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(file.string(), spec)) << out->geterror();
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, values.data())) << out->geterror();
    ASSERT_TRUE(out->close());
}

// The sRGB encoding, written out independently of the code under test (IEC 61966-2-1).
double srgbEncode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

// Random premultiplied linear pixels: alpha 0, 1 and in between, tiny alphas, and colours over
// the whole range an 8-bit file can hold.
Image randomImage(int w, int h, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Image image(w, h);
    for (glm::vec4& c : image.color) {
        const float pick = u(rng);
        const float a = pick < 0.1f   ? 0.0f
                        : pick < 0.3f ? 1.0f
                        : pick < 0.4f ? u(rng) * 0.01f
                                      : u(rng);
        c = glm::vec4(u(rng) * a, u(rng) * a, u(rng) * u(rng) * a, a);
    }
    return image;
}

// Whether every value of `truth` lies in the interval its read-back stands for.
::testing::AssertionResult intervalsHold(const ForeignImage& read, const Image& truth,
                                         float slack = 0.0f) {
    for (std::size_t i = 0; i < truth.color.size(); ++i)
        for (int k = 0; k < 4; ++k) {
            const float v = truth.color[i][k];
            if (v < read.low[i][k] - slack || v > read.high[i][k] + slack)
                return ::testing::AssertionFailure()
                       << "pixel " << i << " channel " << k << ": " << v << " outside ["
                       << read.low[i][k] << ", " << read.high[i][k] << "], read "
                       << read.value[i][k];
        }
    return ::testing::AssertionSuccess();
}

// The issue's acceptance: a PNG oitref writes of a strategy's image passes against that
// strategy's EXR with max error <= 1/255, and against the ground truth reaches the verdict the
// EXR reaches, for an exact and an approximate strategy.
TEST_F(ForeignImageTest, OitrefPngsCompareLikeTheirExrs) {
    Scene scene = loadScene("engine");
    scene.setResolution(96, 64);
    const std::vector<Draw> draws = scene.draws();
    const FrameInput input = frameInput(scene, 0, draws);
    const ReferenceResult truth = renderReference(input, scene.background, {2, false, {}});
    for (const char* id : {"presort-lf", "wboit", "blend-unsorted"}) {
        const RenderResult r =
            render(input, scene.background, id, {2, ExecutionMode::TileParallel, {}});
        const fs::path exr = dir_ / (std::string(id) + ".exr"),
                       png = dir_ / (std::string(id) + ".png");
        writeExr(exr, {r.image});
        writePng(png, r.image);
        const CompareThresholds visible = visibleThresholds();
        const ImageComparison own = compareImageFiles(png, exr, CompareThresholds{});
        EXPECT_LE(own.maxAbs, 1.0 / 255.0) << id;
        EXPECT_TRUE(own.pass) << id << ": max " << own.maxAbs;
        EXPECT_TRUE(own.quantized);
        EXPECT_GT(own.rawMaxAbs, 0.0) << id << ": the decoded values differ by quantization";
        const ImageComparison viaPng =
            compareImages(readForeignImage(png), truth.image, visible, truth.edgeAmbiguous);
        const ImageComparison viaExr =
            compareImages(readForeignImage(exr), truth.image, visible, truth.edgeAmbiguous);
        EXPECT_EQ(viaPng.pass, viaExr.pass) << id;
        EXPECT_EQ(viaExr.pass, std::string(id) == "presort-lf") << id << ": " << viaExr.maxAbs;
    }
}

// Straight-alpha 8-bit sRGB (oitref's own PNG writer, and a 16-bit file written here): every
// written value lies in the interval its code stands for.
TEST_F(ForeignImageTest, StraightSrgbStepsHoldTheWrittenValues) {
    for (std::uint32_t seed = 1; seed <= 4; ++seed) {
        const Image truth = randomImage(37, 23, seed);
        const fs::path png = dir_ / ("a" + std::to_string(seed) + ".png");
        writePng(png, truth);
        const ForeignImage read = readForeignImage(png);
        EXPECT_TRUE(read.quantized);
        EXPECT_TRUE(intervalsHold(read, truth)) << "seed " << seed;
        // 16 bits, written here with an independent encoder.
        std::vector<float> raw;
        for (const glm::vec4& c : truth.color) {
            for (int k = 0; k < 3; ++k)
                raw.push_back(c.a > 0 ? float(srgbEncode(std::min(c[k] / c.a, 1.0f))) : 0.0f);
            raw.push_back(c.a);
        }
        writeRaw(dir_ / "b.png", 37, 23, raw, OIIO::TypeDesc::UINT16, {"R", "G", "B", "A"}, true);
        const ForeignImage wide = readForeignImage(dir_ / "b.png");
        EXPECT_NE(wide.encoding.find("16-bit sRGB"), std::string::npos) << wide.encoding;
        EXPECT_TRUE(intervalsHold(wide, truth)) << "16-bit, seed " << seed;
    }
}

// An OpenEXR data window lies in its display window, which is the frame compared (idiff's
// reading): its pixels where it lies, transparent black around it. A data window reaching
// outside the display window is refused, and the sizes a command compares are the frames'.
TEST_F(ForeignImageTest, DataWindowsLieWhereTheFileSaysInTheirFrame) {
    const int w = 5, h = 3, fullW = 9, fullH = 7, x0 = 3, y0 = 2;
    const auto write = [&](const fs::path& file, int x, int y) {
        OIIO::ImageSpec spec(w, h, 4, OIIO::TypeDesc::FLOAT);
        spec.x = x + 10;  // both windows offset: only their difference places the data
        spec.y = y + 20;
        spec.full_x = 10;
        spec.full_y = 20;
        spec.full_width = fullW;
        spec.full_height = fullH;
        std::vector<float> v;
        for (int p = 0; p < w * h; ++p)
            v.insert(v.end(), {0.25f + 0.01f * float(p), 0.5f, 0.75f, 1.0f});
        auto out = OIIO::ImageOutput::create(file.string());
        ASSERT_TRUE(out && out->open(file.string(), spec));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, v.data()));
        ASSERT_TRUE(out->close());
    };
    write(dir_ / "window.exr", x0, y0);
    EXPECT_EQ(foreignImageSize(dir_ / "window.exr"), std::make_pair(fullW, fullH));
    const ForeignImage image = readForeignImage(dir_ / "window.exr");
    ASSERT_EQ(image.width, fullW);
    ASSERT_EQ(image.height, fullH);
    for (int y = 0; y < fullH; ++y)
        for (int x = 0; x < fullW; ++x) {
            const glm::vec4 got = image.value[std::size_t(y * fullW + x)];
            const bool in = x >= x0 && x < x0 + w && y >= y0 && y < y0 + h;
            const int p = (y - y0) * w + (x - x0);
            const glm::vec4 want =
                in ? glm::vec4(0.25f + 0.01f * float(p), 0.5f, 0.75f, 1.0f) : glm::vec4(0.0f);
            EXPECT_EQ(got, want) << x << "," << y;
            EXPECT_EQ(image.low[std::size_t(y * fullW + x)], want);
            EXPECT_EQ(image.high[std::size_t(y * fullW + x)], want);
        }
    EXPECT_NE(image.encoding.find("data window 5x3 at (3,2)"), std::string::npos) << image.encoding;
    write(dir_ / "beyond.exr", fullW - 2, 0);
    try {
        readForeignImage(dir_ / "beyond.exr");
        ADD_FAILURE() << "a data window beyond its frame was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("reaches outside its display window"),
                  std::string::npos)
            << e.what();
    }
}

// Premultiplied sRGB data (an associated-alpha TIFF: the premultiplied colour encoded, as an
// sRGB render target stores it) and linear premultiplied 8-bit data.
TEST_F(ForeignImageTest, PremultipliedStepsHoldTheWrittenValues) {
    const Image truth = randomImage(41, 17, 9);
    std::vector<float> srgb, linear;
    for (const glm::vec4& c : truth.color) {
        for (int k = 0; k < 3; ++k) {
            srgb.push_back(float(srgbEncode(c[k])));  // the premultiplied colour, encoded
            linear.push_back(c[k]);
        }
        srgb.push_back(c.a);
        linear.push_back(c.a);
    }
    writeRaw(dir_ / "s.tif", 41, 17, srgb, OIIO::TypeDesc::UINT8);
    writeRaw(dir_ / "l.tif", 41, 17, linear, OIIO::TypeDesc::UINT8);
    ForeignImageOptions srgbOptions{InputColorSpace::Srgb, InputAlpha::Premultiplied};
    EXPECT_TRUE(intervalsHold(readForeignImage(dir_ / "s.tif", srgbOptions), truth));
    ForeignImageOptions linearOptions{InputColorSpace::Linear, InputAlpha::Premultiplied};
    const ForeignImage l = readForeignImage(dir_ / "l.tif", linearOptions);
    EXPECT_TRUE(intervalsHold(l, truth));
    for (std::size_t i = 0; i < truth.color.size(); ++i)
        if (!std::isinf(l.high[i].r)) {  // the top code stands for everything above it
            EXPECT_LE(l.high[i].r - l.low[i].r, 1.0f / 255.0f + 1e-6f) << "a step is one code";
        }
}

// Half floats: the interval is half a unit in the last place either side.
TEST_F(ForeignImageTest, HalfStepsHoldTheWrittenValues) {
    Image truth = randomImage(19, 11, 5);
    for (glm::vec4& c : truth.color) c.g *= 40.0f;  // beyond 1: halfs are not clamped
    std::vector<float> raw;
    for (const glm::vec4& c : truth.color)
        for (int k = 0; k < 4; ++k) raw.push_back(c[k]);
    writeRaw(dir_ / "h.exr", 19, 11, raw, OIIO::TypeDesc::HALF);
    const ForeignImage read = readForeignImage(dir_ / "h.exr");
    EXPECT_NE(read.encoding.find("half linear"), std::string::npos) << read.encoding;
    EXPECT_TRUE(intervalsHold(read, truth));
    // An infinity, or a value beyond half's range that became one, is infinitely off a
    // finite value, not within a step of it.
    raw[0] = INFINITY;
    raw[5] = 1e6f;
    writeRaw(dir_ / "inf.exr", 19, 11, raw, OIIO::TypeDesc::HALF);
    const ImageComparison c = compareImages(readForeignImage(dir_ / "inf.exr"), truth, {});
    EXPECT_TRUE(std::isinf(c.maxAbs));
    EXPECT_EQ(c.pixelsOverTolerance, 2u);
    for (std::size_t i = 0; i < truth.color.size(); ++i)
        EXPECT_LE(read.high[i].g - read.low[i].g, std::max(read.value[i].g, 6.2e-5f) / 1024.0f)
            << "half's 11 bits";
}

// A code one or two steps off is an error: the intervals are not so wide that they hide it.
TEST_F(ForeignImageTest, ACodeOffIsSeen) {
    Image truth(8, 8);
    for (std::size_t i = 0; i < truth.color.size(); ++i)
        truth.color[i] = glm::vec4(0.05f + 0.01f * float(i), 0.2f, 0.3f, 1.0f);
    writePng(dir_ / "a.png", truth);
    auto in = OIIO::ImageInput::open((dir_ / "a.png").string());
    std::vector<unsigned char> codes(8 * 8 * 4);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, codes.data()));
    in->close();
    codes[(3 * 8 + 5) * 4 + 0] += 2;  // R of pixel (5, 3)
    OIIO::ImageSpec spec(8, 8, 4, OIIO::TypeDesc::UINT8);
    auto out = OIIO::ImageOutput::create((dir_ / "b.png").string());
    ASSERT_TRUE(out->open((dir_ / "b.png").string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, codes.data()));
    out->close();
    const ImageComparison c = compareImages(readForeignImage(dir_ / "b.png"), truth, {});
    EXPECT_EQ(c.pixelsOverTolerance, 1u);
    EXPECT_EQ(c.worstX, 5);
    EXPECT_EQ(c.worstY, 3);
    EXPECT_GT(c.maxAbs, 0.5 / 255.0 * 0.5) << "at least a step of sRGB at that level";
    EXPECT_FALSE(c.pass);
}

// Channels by name: Z is never alpha, an RGB image compares colour only, two channels are
// refused; a flipped read-back matches only with flipY.
TEST_F(ForeignImageTest, ChannelsGoByNameAndRowsFlip) {
    Image truth = randomImage(6, 5, 3);
    std::vector<float> rgbz, rg;
    for (const glm::vec4& c : truth.color) {
        rgbz.insert(rgbz.end(), {c.r, c.g, c.b, 0.25f});
        rg.insert(rg.end(), {c.r, c.g});
    }
    writeRaw(dir_ / "rgbz.exr", 6, 5, rgbz, OIIO::TypeDesc::FLOAT, {"R", "G", "B", "Z"});
    const ForeignImage read = readForeignImage(dir_ / "rgbz.exr");
    EXPECT_FALSE(read.hasAlpha);
    const ImageComparison c = compareImages(read, truth, {});
    EXPECT_EQ(c.channels, 3);
    EXPECT_EQ(c.maxAbs, 0.0) << "Z taken for alpha would differ";
    writeRaw(dir_ / "rg.exr", 6, 5, rg, OIIO::TypeDesc::FLOAT, {"R", "G"});
    EXPECT_THROW(readForeignImage(dir_ / "rg.exr"), InputError);

    std::vector<float> flipped;
    for (int y = 4; y >= 0; --y)
        for (int x = 0; x < 6; ++x) {
            const glm::vec4& p = truth.at(x, y);
            flipped.insert(flipped.end(), {p.r, p.g, p.b, p.a});
        }
    writeRaw(dir_ / "up.exr", 6, 5, flipped, OIIO::TypeDesc::FLOAT);
    EXPECT_GT(compareImages(readForeignImage(dir_ / "up.exr"), truth, {}).maxAbs, 0.0);
    ForeignImageOptions flip;
    flip.flipY = true;
    EXPECT_EQ(compareImages(readForeignImage(dir_ / "up.exr", flip), truth, {}).maxAbs, 0.0);
}

// Overriding the file's conventions changes what the values mean: a PNG read as linear takes
// its codes for linear values.
TEST_F(ForeignImageTest, OverridesReplaceTheFilesConventions) {
    Image truth(2, 1);
    truth.color = {glm::vec4(0.2f, 0.2f, 0.2f, 1.0f), glm::vec4(0.25f, 0.1f, 0.0f, 0.5f)};
    writePng(dir_ / "a.png", truth);
    const ForeignImage srgb = readForeignImage(dir_ / "a.png");
    EXPECT_NE(srgb.encoding.find("8-bit sRGB (from the file), straight alpha (from the file)"),
              std::string::npos)
        << srgb.encoding;
    ForeignImageOptions linear;
    linear.colorSpace = InputColorSpace::Linear;
    const ForeignImage lin = readForeignImage(dir_ / "a.png", linear);
    EXPECT_NEAR(lin.value[0].r, std::round(srgbEncode(0.2) * 255.0) / 255.0, 1e-6);
    ForeignImageOptions premultiplied;
    premultiplied.alpha = InputAlpha::Premultiplied;
    const ForeignImage pre = readForeignImage(dir_ / "a.png", premultiplied);
    // Stored straight as sRGB(0.5) at alpha 0.5; taken as premultiplied it is decoded directly.
    EXPECT_NEAR(srgb.value[1].r, 0.25f, 0.004f);
    EXPECT_GT(pre.value[1].r, 0.3f);
}

// idiff's thresholds: failpercent lets a share fail, hardfail fails any pixel beyond it, warn
// warns without failing; excluded (edge-ambiguous) pixels are counted apart; a NaN is an
// infinite error.
TEST_F(ForeignImageTest, ThresholdsDecideAsIdiffDoes) {
    Image truth(10, 10);
    Image test = truth;
    test.color[0].r = 0.1f;   // over 0.05
    test.color[1].r = 0.01f;  // over 0.005 only
    std::vector<float> raw;
    for (const glm::vec4& c : test.color) raw.insert(raw.end(), {c.r, c.g, c.b, c.a});
    writeRaw(dir_ / "t.exr", 10, 10, raw, OIIO::TypeDesc::FLOAT);
    const ForeignImage read = readForeignImage(dir_ / "t.exr");
    CompareThresholds t;
    t.fail = 0.05;
    EXPECT_FALSE(compareImages(read, truth, t).pass);
    t.failPercent = 1.0;  // one pixel of 100
    EXPECT_TRUE(compareImages(read, truth, t).pass);
    t.hardFail = 0.08;
    EXPECT_FALSE(compareImages(read, truth, t).pass);
    t.hardFail.reset();
    t.warn = 0.005;
    const ImageComparison w = compareImages(read, truth, t);
    EXPECT_TRUE(w.pass);
    EXPECT_TRUE(w.warning);
    EXPECT_EQ(w.pixelsOverWarn, 2u);
    std::vector<std::uint8_t> exclude(100, 0);
    exclude[0] = 1;
    t = CompareThresholds{};
    t.fail = 0.05;
    const ImageComparison e = compareImages(read, truth, t, exclude);
    EXPECT_TRUE(e.pass);
    EXPECT_EQ(e.excluded, 1u);
    EXPECT_EQ(e.excludedOver, 1u);
    EXPECT_GT(e.maxAbs, 0.09) << "excluded pixels stay in the figures";

    raw[4] = std::nanf("");
    writeRaw(dir_ / "n.exr", 10, 10, raw, OIIO::TypeDesc::FLOAT);
    // The heat map of an infinite error: scaled to the largest finite one.
    const ImageComparison n =
        compareImages(readForeignImage(dir_ / "n.exr"), truth, {}, {}, dir_ / "n.png");
    EXPECT_TRUE(fs::exists(dir_ / "n.png"));
    EXPECT_TRUE(std::isinf(n.maxAbs));
    EXPECT_FALSE(n.pass);
}

// The reference EXR's edge-ambiguous channel is excluded when two files are compared.
TEST_F(ForeignImageTest, TheReferencesEdgeMaskIsExcluded) {
    Image truth(4, 4);
    const std::vector<std::uint8_t> mask{0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    writeExr(dir_ / "ref.exr", {truth, mask});
    Image test = truth;
    test.color[1].g = 0.5f;
    writeExr(dir_ / "test.exr", {test});
    const ImageComparison c = compareImageFiles(dir_ / "test.exr", dir_ / "ref.exr", {});
    EXPECT_TRUE(c.pass);
    EXPECT_EQ(c.excluded, 1u);
    EXPECT_EQ(c.excludedOver, 1u);
}

TEST_F(ForeignImageTest, BadFilesAreRefused) {
    const Image truth = randomImage(64, 64, 2);
    writePng(dir_ / "a.png", truth);
    const auto size = fs::file_size(dir_ / "a.png");
    {
        std::ifstream in(dir_ / "a.png", std::ios::binary);
        std::string bytes(size, '\0');
        in.read(bytes.data(), std::streamsize(size));
        std::ofstream(dir_ / "cut.png", std::ios::binary)
            .write(bytes.data(), std::streamsize(size / 2));
    }
    std::ofstream(dir_ / "junk.exr") << "not an image";
    EXPECT_THROW(readForeignImage(dir_ / "cut.png"), InputError);
    EXPECT_TRUE(test::refusesInput([&] { readForeignImage(dir_ / "junk.exr"); }));
    EXPECT_TRUE(test::refusesInput([&] { readForeignImage(dir_ / "missing.png"); }));
    EXPECT_THROW(compareImages(readForeignImage(dir_ / "a.png"), Image(63, 64), {}), InputError);
    CompareThresholds nan;
    nan.fail = std::nan("");
    EXPECT_THROW(checkThresholds(nan), InputError);
    CompareThresholds percent;
    percent.failPercent = 101;
    EXPECT_THROW(checkThresholds(percent), InputError);
}

}  // namespace
}  // namespace oitref
