// Texture files (scenes/texture_file.h) and the scene format's textures: files written here
// through OpenImageIO in every channel count and depth read back as the codes or values written
// (straight alpha, not premultiplied), sRGB decoded per texel, mip chains; a scene's textures
// by path relative to the scene file, one read per file; generated textures deterministic.
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"
#include "scenes/texture_file.h"
#include "scenes/texture_generators.h"
#include "temp_scene_dir.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace oitref {
namespace {

template <class T>
void writeImage(const std::filesystem::path& file, int w, int h, int channels, OIIO::TypeDesc type,
                const std::vector<T>& pixels) {
    OIIO::ImageSpec spec(w, h, channels, type);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    const auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out && out->open(file.string(), spec) && out->write_image(type, pixels.data()) &&
                out->close())
        << file;
}

// 8-bit RGBA PNG: the codes kept as written, alpha straight (a code at alpha 0 survives), the
// format the encoding names, the full chain.
TEST(TextureFile, EightBitPngKeepsItsCodes) {
    const test::TempSceneDir dir;
    std::vector<std::uint8_t> codes;
    for (int i = 0; i < 5 * 3 * 4; ++i) codes.push_back(std::uint8_t(i * 37 % 256));
    codes[3] = 0;  // texel 0 fully transparent, its colour kept
    writeImage(dir.path() / "t.png", 5, 3, 4, OIIO::TypeDesc::UINT8, codes);
    const auto srgb = readTextureFile(dir.path() / "t.png", TextureEncoding::Srgb, true);
    EXPECT_EQ(srgb->format(), TexelFormat::Srgb8);
    EXPECT_EQ(srgb->levels(), 3);  // 5x3, 2x1, 1x1
    const std::span<const std::uint8_t> read = srgb->codes(0);
    EXPECT_EQ(std::vector<std::uint8_t>(read.begin(), read.end()), codes);
    const auto linear = readTextureFile(dir.path() / "t.png", TextureEncoding::Linear, false);
    EXPECT_EQ(linear->format(), TexelFormat::Unorm8);
    EXPECT_EQ(linear->levels(), 1);
    EXPECT_EQ(linear->texel(0, 1, 0), glm::vec4(decodeUnorm8(codes[4]), decodeUnorm8(codes[5]),
                                                decodeUnorm8(codes[6]), decodeUnorm8(codes[7])));
}

// Grey, grey and alpha, RGB: expanded to RGBA as texture_file.h says.
TEST(TextureFile, FewerChannelsExpandToRgba) {
    const test::TempSceneDir dir;
    writeImage(dir.path() / "g.png", 1, 1, 1, OIIO::TypeDesc::UINT8, std::vector<std::uint8_t>{90});
    writeImage(dir.path() / "ga.png", 1, 1, 2, OIIO::TypeDesc::UINT8,
               std::vector<std::uint8_t>{90, 40});
    writeImage(dir.path() / "rgb.png", 1, 1, 3, OIIO::TypeDesc::UINT8,
               std::vector<std::uint8_t>{10, 20, 30});
    const auto codesOf = [&](const char* name) {
        const auto t = readTextureFile(dir.path() / name, TextureEncoding::Linear, false);
        const std::span<const std::uint8_t> c = t->codes(0);
        return std::vector<std::uint8_t>(c.begin(), c.end());
    };
    EXPECT_EQ(codesOf("g.png"), (std::vector<std::uint8_t>{90, 90, 90, 255}));
    EXPECT_EQ(codesOf("ga.png"), (std::vector<std::uint8_t>{90, 90, 90, 40}));
    EXPECT_EQ(codesOf("rgb.png"), (std::vector<std::uint8_t>{10, 20, 30, 255}));
}

// 16-bit PNG and float EXR: read as float, sRGB colour decoded per texel at load (alpha not),
// EXR's premultiplied colour divided by its alpha; a texel that is not a finite colour >= 0
// with alpha in [0, 1] is refused naming it.
TEST(TextureFile, DeeperImagesReadAsFloat) {
    const test::TempSceneDir dir;
    writeImage(dir.path() / "d.png", 1, 1, 4, OIIO::TypeDesc::UINT16,
               std::vector<std::uint16_t>{65535, 32768, 0, 16384});
    const auto t = readTextureFile(dir.path() / "d.png", TextureEncoding::Srgb, false);
    EXPECT_EQ(t->format(), TexelFormat::Float32);
    const glm::vec4 c = t->texel(0, 0, 0);
    const double v = 32768.0 / 65535.0;
    EXPECT_NEAR(c.r, 1.0, 1e-6);
    EXPECT_NEAR(c.g, std::pow((v + 0.055) / 1.055, 2.4), 1e-6);
    EXPECT_EQ(c.b, 0.0f);
    EXPECT_NEAR(c.a, 16384.0 / 65535.0, 1e-6);
    // OpenEXR holds premultiplied colour: read back straight, linear by default.
    writeImage(dir.path() / "p.exr", 1, 1, 4, OIIO::TypeDesc::FLOAT,
               std::vector<float>{0.25f, 0.125f, 0.0625f, 0.5f});
    const auto p = readTextureFile(dir.path() / "p.exr", std::nullopt, false);
    EXPECT_EQ(p->texel(0, 0, 0), glm::vec4(0.5f, 0.25f, 0.125f, 0.5f));
    const auto refusal = [&](const char* name, std::vector<float> texels) {
        writeImage(dir.path() / name, 2, 1, 4, OIIO::TypeDesc::FLOAT, texels);
        try {
            readTextureFile(dir.path() / name, TextureEncoding::Linear, true);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("read");
    };
    EXPECT_NE(
        refusal("nan.exr", {0.5f, 2.0f, 0.25f, 1.0f, 1.0f, NAN, 0.0f, 1.0f})
            .find("nan.exr: texel (1, 0) has a colour that is negative or not a finite number"),
        std::string::npos);
    EXPECT_NE(refusal("neg.exr", {-0.5f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f})
                  .find("neg.exr: texel (0, 0) has a colour that is negative"),
              std::string::npos);
    EXPECT_NE(refusal("alpha.exr", {0.5f, 0.5f, 0.5f, 1.0f, 0.5f, 0.5f, 0.5f, 1.5f})
                  .find("alpha.exr: texel (1, 0) has an alpha outside [0, 1]"),
              std::string::npos);
}

// A scene's texture by a path relative to the scene file; two materials that name one file
// share one texture; a generated texture is the same bits every time.
TEST(TextureFile, SceneTexturesResolveBesideTheSceneAndAreReadOnce) {
    const test::TempSceneDir dir;
    std::filesystem::create_directories(dir.path() / "textures");
    writeImage(dir.path() / "textures/t.png", 2, 2, 4, OIIO::TypeDesc::UINT8,
               std::vector<std::uint8_t>(16, 128));
    const std::filesystem::path file = dir.write("s.json", R"({
        "materials": {
            "a": {"model": "unlit", "base_color_texture": "textures/t.png"},
            "b": {"model": "lambert", "base_color_texture": {"file": "textures/t.png",
                  "sampler": {"wrap_u": "mirrored-repeat", "min_filter": "nearest"}},
                  "alpha_mode": "mask"},
            "c": {"model": "unlit", "base_color_texture": {"generate": "smoke", "size": 16, "seed": 4}}
        },
        "objects": [{"material": "a", "mesh": {"generator": "quad"}},
                    {"material": "b", "mesh": {"generator": "quad"}},
                    {"material": "c", "mesh": {"generator": "quad"}}]})");
    const Scene s = loadScene(file.string());
    const TextureSlot& a = base(s.materials.at(0)).baseColorTexture;
    const TextureSlot& b = base(s.materials.at(1)).baseColorTexture;
    const TextureSlot& c = base(s.materials.at(2)).baseColorTexture;
    ASSERT_TRUE(a && b && c);
    EXPECT_EQ(a.texture, b.texture);
    EXPECT_EQ(a.source, "textures/t.png");
    EXPECT_EQ(b.sampler.wrapU, WrapMode::MirroredRepeat);
    EXPECT_EQ(b.sampler.wrapV, WrapMode::Repeat);
    EXPECT_EQ(b.sampler.minFilter, TexelFilter::Nearest);
    EXPECT_EQ(base(s.materials.at(1)).alphaMode, AlphaMode::Mask);
    EXPECT_EQ(base(s.materials.at(1)).alphaCutoff, 0.5f);  // glTF's default
    const auto again = generateTexture(TexturePattern::Smoke, 16, 4);
    ASSERT_EQ(c.texture->levels(), again->levels());
    for (int l = 0; l < again->levels(); ++l) {
        const std::span<const std::uint8_t> x = c.texture->codes(l), y = again->codes(l);
        EXPECT_TRUE(std::equal(x.begin(), x.end(), y.begin(), y.end())) << "level " << l;
    }
}

}  // namespace
}  // namespace oitref
