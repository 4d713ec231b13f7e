// Texture files (scenes/texture_file.h) and the scene format's textures: files written here
// through OpenImageIO in every channel count and depth read back as the codes or values written
// (straight alpha, not premultiplied), sRGB decoded per texel, mip chains; a scene's textures
// by path relative to the scene file, one read per file; generated textures deterministic;
// texture transforms; and glTF documents' textures (external, data URI and buffer-view images,
// samplers, KHR_texture_transform, texture coordinates as the file holds them, Assimp's
// reordered meshes and materials matched back to the document's).
#include "reference/reference_renderer.h"
#include "scenes/scene_error.h"
#include "scenes/scene_loader.h"
#include "scenes/texture_file.h"
#include "scenes/texture_generators.h"
#include "temp_scene_dir.h"
#include "tests/support/gltf_builder.h"
#include "tests/support/oitref_command.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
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

// A scene's textures in every role: the emissive texture sRGB and the metallic-roughness one
// linear by default (glTF's encodings), each with its own coordinate set, from one file decoded
// once per encoding; a second set on an inline mesh; a float metallic-roughness texture whose
// channel exceeds 1 refused naming the file and the key.
TEST(TextureFile, SceneTexturesInEveryRoleAndTwoSets) {
    const test::TempSceneDir dir;
    writeImage(dir.path() / "t.png", 2, 2, 4, OIIO::TypeDesc::UINT8,
               std::vector<std::uint8_t>(16, 128));
    const std::filesystem::path file = dir.write("s.json", R"({
        "materials": {
            "p": {"model": "pbr", "base_color_texture": "t.png",
                  "emissive": [1, 1, 1], "emissive_texture": {"file": "t.png", "tex_coord": 1},
                  "metallic_roughness_texture": {"file": "t.png", "tex_coord": 1}}
        },
        "objects": [{"material": "p", "mesh": {"positions": [0,0,0, 1,0,0, 0,1,0],
                     "indices": [0, 1, 2], "uvs": [0,0, 1,0, 0,1], "uvs1": [0,0, 2,0, 0,2]}}]})");
    const Scene s = loadScene(file.string());
    const PbrMaterial& p = std::get<PbrMaterial>(s.materials.at(0));
    ASSERT_TRUE(p.baseColorTexture && p.emissiveTexture && p.metallicRoughnessTexture);
    EXPECT_EQ(p.baseColorTexture.texture, p.emissiveTexture.texture);
    EXPECT_EQ(p.emissiveTexture.texture->format(), TexelFormat::Srgb8);
    EXPECT_EQ(p.metallicRoughnessTexture.texture->format(), TexelFormat::Unorm8);
    EXPECT_EQ(p.baseColorTexture.texCoord, 0);
    EXPECT_EQ(p.emissiveTexture.texCoord, 1);
    EXPECT_EQ(p.metallicRoughnessTexture.texCoord, 1);
    EXPECT_EQ(s.meshes.at(0).uvs1, (std::vector<glm::vec2>{{0, 0}, {2, 0}, {0, 2}}));

    // A generated pattern in the metallic-roughness role: its codes read as linear.
    const std::filesystem::path generated = dir.write("g.json", R"({
        "materials": {"p": {"model": "pbr",
                            "metallic_roughness_texture": {"generate": "smoke", "size": 8}}},
        "objects": [{"material": "p", "mesh": {"generator": "quad"}}]})");
    const Scene g = loadScene(generated.string());
    const TextureSlot& mr = std::get<PbrMaterial>(g.materials.at(0)).metallicRoughnessTexture;
    ASSERT_TRUE(mr);
    EXPECT_EQ(mr.texture->format(), TexelFormat::Unorm8);
    const auto smoke = generateTexture(TexturePattern::Smoke, 8, 1);
    EXPECT_TRUE(std::ranges::equal(mr.texture->codes(0), smoke->codes(0)));
    EXPECT_EQ(mr.texture->levels(), smoke->levels());

    writeImage(dir.path() / "bright.exr", 1, 1, 4, OIIO::TypeDesc::FLOAT,
               std::vector<float>{0.5f, 1.5f, 0.5f, 1.0f});
    const std::filesystem::path bright = dir.write("b.json", R"({
        "materials": {"p": {"model": "pbr", "metallic_roughness_texture": "bright.exr"}},
        "objects": [{"material": "p", "mesh": {"generator": "quad"}}]})");
    try {
        loadScene(bright.string());
        ADD_FAILURE() << "a metallic-roughness texture with a channel above 1 was read";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("metallic_roughness_texture"), std::string::npos) << what;
        EXPECT_NE(what.find("bright.exr: a metallic-roughness texture's channels must lie in "
                            "[0, 1]"),
                  std::string::npos)
            << what;
    }
}

// The transform's rotation is counter-clockwise in UV space, whose v axis points down: u turns
// towards -v (KhronosGroup/glTF issue #1563, the sample TextureTransformTest's arrow).
TEST(TextureFile, TransformsRotateCounterClockwiseInUvSpace) {
    const UvTransform quarter({0.0f, 0.0f}, float(M_PI / 2), {1.0f, 1.0f});
    EXPECT_NEAR(quarter.apply({1.0f, 0.0f}).x, 0.0f, 1e-7f);
    EXPECT_FLOAT_EQ(quarter.apply({1.0f, 0.0f}).y, -1.0f);
    EXPECT_FLOAT_EQ(quarter.apply({0.0f, 1.0f}).x, 1.0f);
    const UvTransform all({0.5f, -0.25f}, 0.0f, {2.0f, -3.0f});
    EXPECT_EQ(all.apply({1.0f, 1.0f}), glm::vec2(2.5f, -3.25f));
    const UvTransform identity;
    EXPECT_TRUE(identity.isIdentity());
    EXPECT_EQ(identity.apply({0.1f, -0.0f}), glm::vec2(0.1f, -0.0f));

    const test::TempSceneDir dir;
    writeImage(dir.path() / "t.png", 2, 2, 4, OIIO::TypeDesc::UINT8,
               std::vector<std::uint8_t>(16, 128));
    const Scene s = loadScene(dir.write("s.json", R"({
        "materials": {"a": {"model": "unlit", "base_color_texture": {"file": "t.png",
            "transform": {"offset": [0.5, 0.25], "rotation": 0.3, "scale": [2, 1.5]}}}},
        "objects": [{"material": "a", "mesh": {"generator": "quad"}}]})")
                                  .string());
    const UvTransform& t = base(s.materials.at(0)).baseColorTexture.transform;
    EXPECT_EQ(t.offset(), glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(t.rotation(), 0.3f);
    EXPECT_EQ(t.scale(), glm::vec2(2.0f, 1.5f));
    for (const char* bad : {R"({"offset": [1e39, 0]})", R"({"rotation": "x"})", R"({"skew": 1})"})
        EXPECT_THROW(loadScene(dir.write("b.json", std::string(R"({
        "materials": {"a": {"model": "unlit", "base_color_texture": {"file": "t.png",
            "transform": )") + bad + R"(}}},
        "objects": [{"material": "a", "mesh": {"generator": "quad"}}]})")
                                   .string()),
                     SceneError)
            << bad;
}

// A glTF document's image, as an external file, a data URI and a GLB buffer view: the same
// texels; the document's sampler; the texture coordinates as the accessor holds them (not
// Assimp's 1 - v, which loses 0.1f's low bits).
TEST(TextureFile, GltfImagesReadFromFilesDataUrisAndBufferViews) {
    const test::TempSceneDir dir;
    std::vector<std::uint8_t> codes(4 * 4 * 4);
    for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = std::uint8_t(i * 37 % 251);
    writeImage(dir.path() / "t.png", 4, 4, 4, OIIO::TypeDesc::UINT8, codes);
    const std::string png = test::readText(dir.path() / "t.png");
    std::ofstream(dir.path() / "q.bin", std::ios::binary) << test::quadBytes();
    const nlohmann::ordered_json sampler = {
        {"magFilter", 9728}, {"minFilter", 9984}, {"wrapS", 33648}, {"wrapT", 33071}};
    const auto load = [&](const std::string& name, const nlohmann::ordered_json& image) {
        nlohmann::ordered_json g = test::quadGltf("q.bin");
        test::makeTextured(g, image, sampler);
        std::ofstream(dir.path() / name) << g.dump();
        return loadScene((dir.path() / name).string());
    };
    // The GLB holds the quad and the image in its BIN chunk: the image's view after the quad's.
    nlohmann::ordered_json glb = test::quadGltf(std::nullopt);
    test::makeTextured(glb, {{"bufferView", 3}, {"mimeType", "image/png"}}, sampler);
    const std::string bin = test::quadBytes() + png;
    glb["buffers"][0]["byteLength"] = bin.size();
    glb["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 60}, {"byteLength", png.size()}});
    std::ofstream(dir.path() / "b.glb", std::ios::binary) << test::glbContainer(glb, bin);

    const std::vector<Scene> scenes = {
        load("f.gltf", {{"uri", "t.png"}}),
        load("d.gltf", {{"uri", "data:image/png;base64," + test::base64(png)}}),
        loadScene((dir.path() / "b.glb").string())};
    for (const Scene& s : scenes) {
        EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
        const TextureSlot& t = base(s.materials.at(0)).baseColorTexture;
        ASSERT_TRUE(t) << s.source;
        EXPECT_EQ(t.texture->format(), TexelFormat::Srgb8);
        ASSERT_EQ(t.texture->codes(0).size(), codes.size());
        EXPECT_TRUE(std::equal(codes.begin(), codes.end(), t.texture->codes(0).begin()));
        EXPECT_EQ(t.sampler.magFilter, TexelFilter::Nearest);
        EXPECT_EQ(t.sampler.mipmapMode, MipmapMode::Nearest);
        EXPECT_EQ(t.sampler.wrapU, WrapMode::MirroredRepeat);
        EXPECT_EQ(t.sampler.wrapV, WrapMode::ClampToEdge);
        const Mesh& m = s.meshes.at(s.objects.at(0).mesh);
        ASSERT_EQ(m.uvs.size(), 4u);
        for (std::size_t v = 0; v < 4; ++v)
            EXPECT_EQ(m.uvs[v], glm::vec2(test::kQuadUvs[2 * v], test::kQuadUvs[2 * v + 1]))
                << s.source << " vertex " << v;
    }
    EXPECT_NE(1.0f - (1.0f - 0.05f), 0.05f);  // what the accessor read avoids

    // The GLB's image as an emissive and a metallic-roughness texture, without a base colour:
    // its BIN chunk is kept for them too.
    nlohmann::ordered_json roles = glb;
    nlohmann::ordered_json& m = roles["materials"][0];
    m["emissiveTexture"] = m["pbrMetallicRoughness"]["baseColorTexture"];
    m["pbrMetallicRoughness"]["metallicRoughnessTexture"] =
        m["pbrMetallicRoughness"]["baseColorTexture"];
    m["pbrMetallicRoughness"].erase("baseColorTexture");
    std::ofstream(dir.path() / "r.glb", std::ios::binary) << test::glbContainer(roles, bin);
    const Scene r = loadScene((dir.path() / "r.glb").string());
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
    const PbrMaterial& p = std::get<PbrMaterial>(r.materials.at(r.objects.at(0).material));
    ASSERT_TRUE(p.emissiveTexture && p.metallicRoughnessTexture);
    EXPECT_FALSE(p.baseColorTexture);
    EXPECT_EQ(p.emissiveTexture.texture->format(), TexelFormat::Srgb8);
    EXPECT_EQ(p.metallicRoughnessTexture.texture->format(), TexelFormat::Unorm8);
    EXPECT_TRUE(std::equal(codes.begin(), codes.end(),
                           p.metallicRoughnessTexture.texture->codes(0).begin()));
}

// Normalized integer coordinates convert as glTF 2.0 "Accessors" says (c / 65535, c / 255):
// Assimp's copy of them is not used.
TEST(TextureFile, GltfNormalizedTexcoordsConvertAsTheSpecificationSays) {
    const test::TempSceneDir dir;
    std::ofstream(dir.path() / "q.bin", std::ios::binary) << test::quadBytes();
    const std::uint16_t shorts[8] = {6553, 19660, 45874, 19660, 45874, 3276, 65535, 0};
    const std::uint8_t bytes[8] = {25, 76, 178, 76, 178, 12, 255, 0};
    for (const bool wide : {true, false}) {
        nlohmann::ordered_json g = test::quadGltf("q.bin");
        test::makeTextured(
            g, {{"uri", std::string("data:image/png;base64,") + test::kOneTexelPngBase64}});
        const std::string data = wide ? std::string(reinterpret_cast<const char*>(shorts), 16)
                                      : std::string(reinterpret_cast<const char*>(bytes), 8);
        g["buffers"][1] = {{"byteLength", data.size()},
                           {"uri", "data:application/octet-stream;base64," + test::base64(data)}};
        g["bufferViews"][2]["byteLength"] = data.size();
        g["accessors"][2]["componentType"] = wide ? 5123 : 5121;
        g["accessors"][2]["normalized"] = true;
        std::ofstream(dir.path() / "n.gltf") << g.dump();
        const Scene s = loadScene((dir.path() / "n.gltf").string());
        EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
        const Mesh& m = s.meshes.at(s.objects.at(0).mesh);
        ASSERT_EQ(m.uvs.size(), 4u);
        for (std::size_t v = 0; v < 4; ++v)
            for (int c = 0; c < 2; ++c)
                EXPECT_EQ(m.uvs[v][c], wide ? float(shorts[2 * v + c]) / 65535.0f
                                            : float(bytes[2 * v + c]) / 255.0f)
                    << (wide ? "UNSIGNED_SHORT" : "UNSIGNED_BYTE") << " vertex " << v;
    }
}

// Assimp numbers meshes and materials in the order its reader reaches them: every object of
// TextureTransformTest still gets the material the document gives its node's mesh, with that
// material's texture and transform.
TEST(TextureFile, GltfMaterialsFollowTheDocumentWhereverAssimpPutsThem) {
    const std::filesystem::path file =
        "/usr/share/assimp/models/glTF2/textureTransform/TextureTransformTest.gltf";
    const Scene s = loadScene(file.string());
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
    std::ifstream in(file);
    const nlohmann::json g = nlohmann::json::parse(in);
    std::map<std::string, std::string> materialOfNode;
    for (const auto& node : g["nodes"])
        materialOfNode[node["name"]] =
            g["materials"][g["meshes"][int(node["mesh"])]["primitives"][0]["material"].get<int>()]
             ["name"];
    ASSERT_EQ(s.objects.size(), materialOfNode.size());
    for (const SceneObject& o : s.objects)
        EXPECT_EQ(base(s.materials.at(o.material)).name, materialOfNode.at(o.name)) << o.name;
    // The sample's markers say where the transformed arrow must point: a quad spans
    // [-0.5, 0.5]^2 with uv (0, 0) at its top left, the untransformed arrow's tip is at the
    // "Not Supported" marker, and a correct transform maps the "Correct" marker's uv onto that
    // tip (and the "Error" marker's, the opposite rotation, elsewhere).
    const auto uvOfMarker = [&](const std::string& node) {
        for (const auto& n : g["nodes"])
            if (n["name"] == node)
                return glm::vec2(0.5f + n["translation"][0].get<float>(),
                                 0.5f - n["translation"][1].get<float>());
        ADD_FAILURE() << "no node " << node;
        return glm::vec2(0.0f);
    };
    const glm::vec2 tip = uvOfMarker("Rotation - Not Supported");
    for (const Material& m : s.materials) {
        const MaterialBase& b = base(m);
        if (b.name == "Rotation") {
            const UvTransform& t = b.baseColorTexture.transform;
            EXPECT_LT(glm::distance(t.apply(uvOfMarker("Rotation - Correct")), tip), 1e-3f);
            EXPECT_GT(glm::distance(t.apply(uvOfMarker("Rotation - Error")), tip), 0.1f);
        }
        if (b.name == "Scale") {
            EXPECT_LT(
                glm::distance(b.baseColorTexture.transform.apply(uvOfMarker("Scale - Correct")),
                              uvOfMarker("Scale - Not Supported")),
                1e-3f);
        }
        if (b.name == "Rotation") {
            EXPECT_EQ(b.baseColorTexture.transform.rotation(), 0.39269908169872414f);
            EXPECT_EQ(b.baseColorTexture.source, "Arrow.png");
        }
        if (b.name == "All") {
            EXPECT_EQ(b.baseColorTexture.transform.offset(), glm::vec2(-0.2f, -0.1f));
            EXPECT_EQ(b.baseColorTexture.transform.scale(), glm::vec2(1.5f));
        }
    }
}

// ClearCoatTest's BLEND material takes its alpha from PartialCoating_Alpha.png: it rendered
// opaque while textures were left out.
TEST(TextureFile, GltfTextureAlphaMakesClearCoatTestTransparent) {
    Scene s = loadScene("/usr/share/assimp/models/glTF2/ClearCoat-glTF/ClearCoatTest.gltf");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("normal textures"), std::string::npos) << s.warnings[0];
    EXPECT_NE(s.warnings[0].find("the extension KHR_materials_clearcoat"), std::string::npos)
        << s.warnings[0];
    s.setResolution(96, 96);
    const std::vector<Draw> draws = s.draws();
    const ReferenceResult r = renderReference(frameInput(s, 0, draws), s.background, {});
    std::uint32_t deepest = 0;
    for (const std::uint32_t c : r.image.transparentCount) deepest = std::max(deepest, c);
    EXPECT_GE(deepest, 1u);
}

}  // namespace
}  // namespace oitref
