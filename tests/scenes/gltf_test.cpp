// glTF 2.0 in and out (scenes/gltf_scene.h, gltf_writer.h, frame_description.h): an exported
// frame imports as the same image bit for bit, on every catalogue scene kind (lit meshes, lights,
// programmable alpha, an identity projection glTF cannot express, a frame of a camera path);
// the frame description's matrices are the pipeline's; the samples of Debian's
// assimp-testmodels load with their cameras (checked against glTF's projection formulas) and
// validate; glTF materials map by alphaMode; what cannot be loaded is refused with its reason.
#include "app/verdict.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/gltf_writer.h"
#include "scenes/json_parse.h"
#include "scenes/scene_loader.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <fstream>
#include <map>
#include <random>
#include <set>

namespace oitref {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = "/usr/share/assimp/models/glTF2";

class GltfTest : public testing::Test {
protected:
    void SetUp() override {
        dir_ =
            fs::temp_directory_path() / ("oitref-gltf-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // Writes the export of `scene`'s frame into dir_/NAME.gltf (+ .bin); returns the path.
    fs::path write(const Scene& scene, int frame, const std::string& name,
                   GltfDocument* out = nullptr) const {
        GltfDocument doc = exportGltf(scene, frame, name + ".bin");
        std::ofstream(dir_ / (name + ".gltf")) << doc.gltf.dump(1);
        std::ofstream(dir_ / (name + ".bin"), std::ios::binary)
            .write(reinterpret_cast<const char*>(doc.bin.data()), std::streamsize(doc.bin.size()));
        for (const ExportedImage& image : doc.images) {
            const Texture& t = *image.texture;
            const std::string file = (dir_ / image.name).string();
            OIIO::ImageSpec spec(t.width(image.level), t.height(image.level), 4,
                                 OIIO::TypeDesc::UINT8);
            spec.attribute("oiio:UnassociatedAlpha", 1);
            const auto png = OIIO::ImageOutput::create(file);
            EXPECT_TRUE(png && png->open(file, spec) &&
                        png->write_image(OIIO::TypeDesc::UINT8, t.codes(image.level).data()) &&
                        png->close())
                << file;
        }
        if (out) *out = std::move(doc);
        return dir_ / (name + ".gltf");
    }
    fs::path dir_;
};

Image renderFrame(const Scene& scene, int frame, const std::string& strategy) {
    const std::vector<Draw> draws = scene.draws();
    return render(frameInput(scene, frame, draws), scene.background, strategy,
                  {2, ExecutionMode::TileParallel, {}})
        .image;
}

bool sameBits(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0 &&
           a.depth == b.depth && a.transparentCount == b.transparentCount;
}

// Expects loading `spec` to throw a SceneError that mentions `mentions`.
void expectRefused(const std::string& spec, const std::string& mentions) {
    try {
        loadScene(spec);
        ADD_FAILURE() << spec << " loaded; expected: " << mentions;
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
    }
}

// The acceptance: export then import gives the same image bit for bit.
TEST_F(GltfTest, ExportThenImportGivesTheSameImageBitForBit) {
    struct Case {
        const char* spec;
        int frame;
    };
    // Lit meshes (engine), three materials with two-sided glass (three-objects), an identity
    // projection (planes), lights (many-lights), a lens alpha (half-moon), a camera path's
    // frame 3 (three-meshes-pan), a camera inside the scene (atrium).
    for (const Case c :
         {Case{"engine", 0}, Case{"three-objects", 0}, Case{"planes", 0}, Case{"many-lights", 0},
          Case{"half-moon", 0}, Case{"three-meshes-pan", 3}, Case{"atrium", 0}}) {
        Scene scene = loadScene(c.spec);
        scene.setResolution(64, 48);
        const fs::path file = write(scene, c.frame, "rt");
        const Scene back = loadScene(file.string());
        EXPECT_TRUE(back.warnings.empty()) << c.spec;
        for (const char* id : {"presort-lf", "wboit", "blend-unsorted"})
            EXPECT_TRUE(sameBits(renderFrame(scene, c.frame, id), renderFrame(back, 0, id)))
                << c.spec << " " << id;
    }
}

// Alpha modes survive an export: the glTF says MASK with its cutoff and OPAQUE, extras.oitref
// gives the modes back exactly, and the image is the same bits; a texture that is not 8-bit
// sRGB (glTF's base colour) is refused by its material's name.
TEST_F(GltfTest, ExportKeepsAlphaModesAndRefusesLinearTextures) {
    Scene scene = loadScene("planes:n=4");
    scene.setResolution(32, 32);
    std::visit([](auto& m) { m.alphaMode = AlphaMode::Mask, m.alphaCutoff = 0.3f; },
               scene.materials.at(scene.objects.at(0).material));
    std::visit([](auto& m) { m.alphaMode = AlphaMode::Opaque; },
               scene.materials.at(scene.objects.at(1).material));
    GltfDocument doc;
    const Scene back = loadScene(write(scene, 0, "modes", &doc).string());
    std::set<std::string> modes;
    for (const Json& m : doc.gltf["materials"]) {
        modes.insert(m["alphaMode"].get<std::string>());
        if (m["alphaMode"] == "MASK") {
            EXPECT_EQ(m["alphaCutoff"].get<double>(), double(0.3f));
        }
    }
    EXPECT_EQ(modes, (std::set<std::string>{"MASK", "OPAQUE", "BLEND"}));
    EXPECT_EQ(base(back.materials.at(back.objects.at(0).material)).alphaMode, AlphaMode::Mask);
    EXPECT_EQ(base(back.materials.at(back.objects.at(0).material)).alphaCutoff, 0.3f);
    EXPECT_EQ(base(back.materials.at(back.objects.at(1).material)).alphaMode, AlphaMode::Opaque);
    EXPECT_TRUE(sameBits(renderFrame(scene, 0, "presort-lf"), renderFrame(back, 0, "presort-lf")));
    Scene linear = loadScene("foliage");
    std::visit(
        [](auto& m) {
            const Texture& t = *m.baseColorTexture.texture;
            m.baseColorTexture.texture = std::make_shared<const Texture>(Texture::fromCodes(
                t.width(0), t.height(0), TexelFormat::Unorm8,
                std::vector<std::uint8_t>(t.codes(0).begin(), t.codes(0).end()), true));
        },
        linear.materials.at(0));
    try {
        exportGltf(linear, 0, "f.bin");
        ADD_FAILURE() << "a linear texture was exported as glTF's sRGB base colour";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("material 'wall': its base_color_texture"),
                  std::string::npos)
            << e.what();
    }
}

// The slot of `m` in `role`, nullptr where its model has none.
const TextureSlot* slotOf(const Material& m, TextureRole role) {
    if (role == TextureRole::BaseColor) return &base(m).baseColorTexture;
    if (role == TextureRole::Emissive) return &base(m).emissiveTexture;
    const PbrMaterial* p = std::get_if<PbrMaterial>(&m);
    return p ? &p->metallicRoughnessTexture : nullptr;
}

// For each texture `was` has: its role, it, and the slot of `is` in that role.
std::vector<std::tuple<TextureRole, const TextureSlot*, const TextureSlot*>>
slotPairs(const Material& was, const Material& is) {
    std::vector<std::tuple<TextureRole, const TextureSlot*, const TextureSlot*>> pairs;
    forEachTexture(was, [&](TextureRole role, const TextureSlot& slot) {
        pairs.emplace_back(role, &slot, slotOf(is, role));
    });
    return pairs;
}

// foliage with a texture in every role: the wall (Lambert) glows through an emissive texture
// read from a second coordinate set, the glass (physically based) takes its roughness and
// metallic from a linear metallic-roughness texture on that set too.
Scene everyTextureRole() {
    Scene scene = loadScene("foliage");
    const auto linear = [](const Texture& t) {
        return std::make_shared<const Texture>(Texture::fromCodes(
            t.width(0), t.height(0), TexelFormat::Unorm8,
            std::vector<std::uint8_t>(t.codes(0).begin(), t.codes(0).end()), true));
    };
    std::uint32_t wall = 0, glass = 0;
    for (std::uint32_t i = 0; i < scene.materials.size(); ++i) {
        if (base(scene.materials[i]).name == "wall") wall = i;
        if (base(scene.materials[i]).name == "glass") glass = i;
    }
    std::visit(
        [](auto& m) {
            m.emissive = {0.4f, 0.3f, 0.1f};
            m.emissiveTexture = m.baseColorTexture;
            m.emissiveTexture.texCoord = 1;
            m.emissiveTexture.transform = UvTransform({0.1f, 0.2f}, 0.3f, {1.5f, 1.5f});
        },
        scene.materials.at(wall));
    PbrMaterial& g = std::get<PbrMaterial>(scene.materials.at(glass));
    g.metallic = 0.8f;
    g.metallicRoughnessTexture = base(scene.materials.at(wall)).baseColorTexture;
    g.metallicRoughnessTexture.texture = linear(*g.metallicRoughnessTexture.texture);
    g.metallicRoughnessTexture.texCoord = 1;
    for (const SceneObject& o : scene.objects)
        if (o.material == wall || o.material == glass) {
            Mesh& m = scene.meshes.at(o.mesh);
            m.uvs1.clear();
            for (const glm::vec2& uv : m.uvs) m.uvs1.push_back(uv * 2.0f + 0.25f);
        }
    return scene;
}

// Textured frames (texture alpha, alpha testing, every sampler of the built-in scenes, a
// transform, a texture in every role, two coordinate sets) export with their images, every mip
// level as a PNG, glTF's samplers, texCoord and KHR_texture_transform, and read back to the
// same textures and the same image, bit for bit.
TEST_F(GltfTest, TexturedFramesExportAndReadBackBitForBit) {
    Scene transformed = loadScene("foliage");
    std::visit(
        [](auto& m) {
            m.baseColorTexture.transform = UvTransform({0.25f, -0.5f}, 0.7f, {2.0f, -1.5f});
        },
        transformed.materials.at(1));
    std::vector<std::pair<std::string, Scene>> scenes;
    for (const char* spec : {"particles-textured", "three-objects:teapot_material=checker"})
        scenes.emplace_back(spec, loadScene(spec));
    scenes.emplace_back("foliage, leaf transformed", std::move(transformed));
    scenes.emplace_back("foliage, every texture role", everyTextureRole());
    for (auto& [spec, scene] : scenes) {
        scene.setResolution(64, 48);
        GltfDocument doc;
        const fs::path file = write(scene, 0, "t", &doc);
        ASSERT_FALSE(doc.images.empty()) << spec;
        const Scene back = loadScene(file.string());
        EXPECT_TRUE(
            sameBits(renderFrame(scene, 0, "presort-lf"), renderFrame(back, 0, "presort-lf")))
            << spec;
        const std::vector<Draw> a = scene.draws(), b = back.draws();
        EXPECT_EQ(renderReference(frameInput(scene, 0, a), scene.background, {}).image.color,
                  renderReference(frameInput(back, 0, b), back.background, {}).image.color)
            << spec;
        ASSERT_EQ(back.materials.size(), scene.materials.size()) << spec;
        for (std::size_t i = 0; i < scene.materials.size(); ++i) {
            ASSERT_EQ(back.materials[i].index(), scene.materials[i].index()) << spec;
            for (const auto& [role, was, is] : slotPairs(scene.materials[i], back.materials[i])) {
                const std::string where =
                    spec + " material " + std::to_string(i) + " " + std::string(textureKey(role));
                ASSERT_TRUE(is && *is) << where;
                ASSERT_EQ(is->texture->format(), was->texture->format()) << where;
                ASSERT_EQ(is->texture->levels(), was->texture->levels()) << where;
                for (int l = 0; l < was->texture->levels(); ++l)
                    EXPECT_TRUE(std::ranges::equal(is->texture->codes(l), was->texture->codes(l)))
                        << where << " level " << l;
                EXPECT_EQ(is->texCoord, was->texCoord) << where;
                EXPECT_EQ(is->sampler.magFilter, was->sampler.magFilter) << where;
                EXPECT_EQ(is->sampler.wrapU, was->sampler.wrapU) << where;
                EXPECT_EQ(is->sampler.maxLod, was->sampler.maxLod) << where;
                EXPECT_EQ(is->transform.rotation(), was->transform.rotation()) << where;
                EXPECT_EQ(is->transform.scale(), was->transform.scale()) << where;
            }
        }
        // A description whose textures are damaged is refused naming the key.
        for (std::size_t i = 0; i < doc.frame["materials"].size(); ++i) {
            if (!doc.frame["materials"][i].contains("base_color_texture")) continue;
            const std::string key =
                "extras.oitref.materials[" + std::to_string(i) + "].base_color_texture";
            Json damaged = doc.gltf;
            Json& t = damaged["extras"]["oitref"]["materials"][i]["base_color_texture"];
            t["levels"] = {t["levels"][0], t["levels"][0]};
            std::ofstream(dir_ / "d.gltf") << damaged.dump();
            expectRefused((dir_ / "d.gltf").string(), key + ".levels: 2 levels");
            t["levels"] = {"../outside.png"};
            std::ofstream(dir_ / "d.gltf") << damaged.dump();
            expectRefused((dir_ / "d.gltf").string(), "lies outside");
            t["levels"] = {"missing.png"};
            std::ofstream(dir_ / "d.gltf") << damaged.dump();
            expectRefused((dir_ / "d.gltf").string(), key + ".levels[0]");
            damaged["extras"]["oitref"]["materials"][i]["base_color_texture"] =
                doc.frame["materials"][i]["base_color_texture"];
            damaged["extras"]["oitref"]["materials"][i]["base_color_texture"]["sampler"]["wrap_u"] =
                "clamp";
            std::ofstream(dir_ / "d.gltf") << damaged.dump();
            expectRefused((dir_ / "d.gltf").string(), key + ".sampler.wrap_u");
            break;
        }
        // Without extras.oitref the glTF's own textures, samplers and transforms are read.
        Json plain = doc.gltf;
        plain.erase("extras");
        std::ofstream(dir_ / "plain.gltf") << plain.dump();
        const Scene fromGltf = loadScene((dir_ / "plain.gltf").string());
        EXPECT_TRUE(fromGltf.warnings.empty()) << fromGltf.warnings.front();
        // Assimp orders the materials its own way (gltf_assimp_match.h): by name here.
        std::map<std::string, const Material*> byName;
        for (const Material& m : fromGltf.materials) byName[base(m).name] = &m;
        std::set<std::uint32_t> drawn;
        for (const SceneObject& o : scene.objects) drawn.insert(o.material);
        for (const std::uint32_t i : drawn) {
            if (!textured(scene.materials[i])) continue;
            ASSERT_TRUE(byName.count(base(scene.materials[i]).name)) << spec << " material " << i;
            for (const auto& [role, was, is] :
                 slotPairs(scene.materials[i], *byName[base(scene.materials[i]).name])) {
                const std::string where =
                    spec + " material " + std::to_string(i) + " " + std::string(textureKey(role));
                ASSERT_TRUE(is && *is) << where;
                EXPECT_TRUE(std::ranges::equal(is->texture->codes(0), was->texture->codes(0)))
                    << where;
                EXPECT_EQ(is->texCoord, was->texCoord) << where;
                EXPECT_EQ(is->sampler.minFilter, was->sampler.minFilter) << where;
                EXPECT_EQ(is->sampler.mipmapMode, was->sampler.mipmapMode) << where;
                EXPECT_EQ(is->sampler.wrapV, was->sampler.wrapV) << where;
                EXPECT_EQ(is->transform.offset(), was->transform.offset()) << where;
            }
        }
    }
}

// The frame description holds the pipeline's matrices, the draws in order and every material.
TEST_F(GltfTest, FrameDescriptionIsThePipelinesFrame) {
    Scene scene = loadScene("three-objects");
    scene.setResolution(80, 60);
    GltfDocument doc;
    write(scene, 0, "f", &doc);
    const Json& f = doc.frame;
    EXPECT_EQ(f["viewport"]["width"], 80);
    const View v = scene.view(0);
    ASSERT_EQ(f["draws"].size(), scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Json& d = f["draws"][i];
        EXPECT_EQ(d["name"], scene.objects[i].name);
        EXPECT_EQ(d["triangles"], scene.meshes[scene.objects[i].mesh].triangleCount());
        const glm::dmat4 expected =
            glm::dmat4(v.clipFromView) *
            (glm::dmat4(v.viewFromWorld) * glm::dmat4(scene.objects[i].worldFromObject));
        for (int k = 0; k < 16; ++k)
            EXPECT_EQ(d["clip_from_object"][k].get<double>(),
                      double(float(expected[k / 4][k % 4])));
        // The glTF node of draw i is node i, with the object's exact matrix.
        const Json& node = doc.gltf["nodes"][i];
        for (int k = 0; k < 16; ++k)
            EXPECT_EQ(node["matrix"][k].get<double>(),
                      double(scene.objects[i].worldFromObject[k / 4][k % 4]));
    }
    EXPECT_EQ(f["materials"].size(), scene.materials.size());
    EXPECT_EQ(doc.gltf["extras"]["oitref"], f);
    // The glTF camera is the perspective of the scene's camera.
    const Json& cam = doc.gltf["cameras"][0]["perspective"];
    EXPECT_NEAR(cam["yfov"].get<double>(), glm::radians(double(scene.camera.fovYDegrees)), 1e-6);
    EXPECT_NEAR(cam["aspectRatio"].get<double>(), 80.0 / 60.0, 1e-6);
}

// Cameras.gltf: a perspective and an orthographic camera at (0.5, 0.5, 3) looking down -Z;
// their matrices are glTF's formulas, computed here independently.
TEST_F(GltfTest, CamerasSampleLoadsBothCameras) {
    const std::string file = (kModels / "cameras/Cameras.gltf").string();
    const Scene persp = loadScene(file);
    const double t = std::tan(0.35), n = 0.01, f = 100.0;
    const glm::mat4 p = persp.camera.clipFromView;
    EXPECT_FLOAT_EQ(p[0][0], float(1.0 / t));
    EXPECT_FLOAT_EQ(p[1][1], float(1.0 / t));
    EXPECT_FLOAT_EQ(p[2][2], float((f + n) / (n - f)));
    EXPECT_FLOAT_EQ(p[3][2], float(2.0 * f * n / (n - f)));
    EXPECT_EQ(p[2][3], -1.0f);
    EXPECT_EQ(persp.camera.viewFromWorld[3], glm::vec4(-0.5f, -0.5f, -3.0f, 1.0f));
    const Scene ortho = loadScene(file + ":camera=1");
    EXPECT_FLOAT_EQ(ortho.camera.clipFromView[2][2], float(2.0 / (n - f)));
    EXPECT_EQ(ortho.camera.clipFromView[3][3], 1.0f);
    EXPECT_THROW(loadScene(file + ":camera=2"), SceneError);
    for (const Scene* s : {&persp, &ortho}) {
        Scene scene = *s;
        scene.setResolution(48, 48);
        const std::vector<Draw> draws = scene.draws();
        const FrameInput input = frameInput(scene, 0, draws);
        const ReferenceResult truth = renderReference(input, scene.background, {2, false, {}});
        int covered = 0;
        for (const glm::vec4& c : truth.image.color) covered += c.a > 0.0f;
        EXPECT_GT(covered, 48 * 48 / 10) << "the square is in view";
        const RenderResult r =
            render(input, scene.background, "presort-lf", {2, ExecutionMode::TileParallel, {}});
        EXPECT_TRUE(judge(r.image, truth, guaranteeOf(*findStrategy("presort-lf"), {}), {}).pass);
    }
}

// 2CylinderEngine.glb: 34 meshes under a node hierarchy, the file's camera; exact strategies
// validate against the ground truth.
TEST_F(GltfTest, TwoCylinderEngineLoadsAndValidates) {
    Scene scene = loadScene((kModels / "2CylinderEngine-glTF-Binary/2CylinderEngine.glb").string());
    EXPECT_GE(scene.objects.size(), 34u);
    EXPECT_TRUE(scene.camera.explicitMatrices) << "the file's camera";
    scene.setResolution(64, 48);
    const std::vector<Draw> draws = scene.draws();
    const FrameInput input = frameInput(scene, 0, draws);
    const ReferenceResult truth = renderReference(input, scene.background, {2, false, {}});
    int covered = 0;
    for (const glm::vec4& c : truth.image.color) covered += c.a > 0.0f;
    EXPECT_GT(covered, 64 * 48 / 4);
    for (const char* id : {"presort-lf", "peel"}) {
        const RenderResult r =
            render(input, scene.background, id, {2, ExecutionMode::TileParallel, {}});
        EXPECT_TRUE(judge(r.image, truth, guaranteeOf(*findStrategy(id), {}), {}).pass) << id;
    }
}

// A glTF made elsewhere (an export with its extras removed): alphaMode, alphaCutoff,
// doubleSided and KHR_materials_unlit map onto oitref's materials.
TEST_F(GltfTest, GltfMaterialsMapByAlphaMode) {
    Scene scene = loadScene("planes:n=4");
    scene.setResolution(32, 32);
    GltfDocument doc;
    write(scene, 0, "m", &doc);
    Json g = doc.gltf;
    g.erase("extras");
    // The glTF material of draw d (Assimp lists materials in an order of its own; each draw
    // keeps its own).
    ASSERT_GE(scene.objects.size(), 4u);
    const auto materialOf = [&](int d) -> Json& {
        const std::size_t mesh = g["nodes"][d]["mesh"].get<std::size_t>();
        return g["materials"][g["meshes"][mesh]["primitives"][0]["material"].get<std::size_t>()];
    };
    materialOf(0) = {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 0.4}}}},
                     {"alphaMode", "BLEND"}};
    materialOf(1) = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 1, 0, 0.4}}}},
                     {"alphaMode", "MASK"},
                     {"alphaCutoff", 0.3},
                     {"doubleSided", true}};
    materialOf(2) = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 1, 0.4}}}},
                     {"alphaMode", "MASK"}};
    materialOf(3) = {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.4}}}},
                     {"extensions", {{"KHR_materials_unlit", Json::object()}}}};
    g["extensionsUsed"] = {"KHR_materials_unlit"};
    std::ofstream(dir_ / "m.gltf") << g.dump();
    const Scene s = loadScene((dir_ / "m.gltf").string());
    ASSERT_EQ(s.objects.size(), scene.objects.size());
    const auto of = [&](int d) -> const Material& { return s.materials.at(s.objects[d].material); };
    EXPECT_EQ(base(of(0)).alpha.value, 0.4f);
    EXPECT_EQ(base(of(1)).alphaMode, AlphaMode::Mask);
    EXPECT_EQ(base(of(1)).alphaCutoff, 0.3f);
    EXPECT_EQ(opacityOf(base(of(1))), Opacity::AlwaysOpaque) << "MASK at or above the cutoff";
    EXPECT_EQ(base(of(1)).cull, CullMode::None);
    EXPECT_EQ(base(of(0)).cull, CullMode::Back);
    EXPECT_EQ(base(of(2)).alphaCutoff, 0.5f) << "glTF's default cutoff";
    EXPECT_TRUE(shade(of(2), FragmentInput{}, s.lights, glm::vec3(0.0f)).discarded)
        << "0.4 below the cutoff: cut away";
    EXPECT_EQ(base(of(3)).alpha.value, 1.0f) << "OPAQUE by default";
    EXPECT_TRUE(std::holds_alternative<UnlitMaterial>(of(3)));
    EXPECT_TRUE(std::holds_alternative<PbrMaterial>(of(0)));
    EXPECT_EQ(std::get<PbrMaterial>(of(0)).color, glm::vec3(1, 0, 0));
    EXPECT_EQ(s.lights.directionals.size(), 1u) << "a light from the camera when the file has none";
    // planes' identity projection has no glTF camera: the framing camera looks down -Z at the
    // centre of the draws' bounds, and sees all of them.
    EXPECT_FALSE(s.camera.explicitMatrices);
    EXPECT_EQ(s.camera.pose.eye.x, s.camera.pose.target.x);
    EXPECT_GT(s.camera.pose.eye.z, s.camera.pose.target.z);
    Scene framed = s;
    framed.setResolution(32, 32);
    const std::vector<Draw> draws = framed.draws();
    const ReferenceResult truth =
        renderReference(frameInput(framed, 0, draws), framed.background, {2, false, {}});
    EXPECT_GT(truth.image.transparentCount[truth.image.index(16, 16)], 0u);
}

// BoxTexcoords samples one image twice: as the base colour (sRGB) through TEXCOORD_0 and as
// the metallic-roughness texture (linear) through TEXCOORD_1; both sets are read from the
// document's accessors, and nothing is left out.
TEST_F(GltfTest, TwoCoordinateSetsAndAMetallicRoughnessTextureAreRead) {
    const Scene box = loadScene((kModels / "BoxTexcoords-glTF/boxTexcoords.gltf").string());
    EXPECT_TRUE(box.warnings.empty()) << box.warnings.front();
    ASSERT_EQ(box.objects.size(), 1u);
    const PbrMaterial& m = std::get<PbrMaterial>(box.materials.at(box.objects[0].material));
    ASSERT_TRUE(m.baseColorTexture);
    ASSERT_TRUE(m.metallicRoughnessTexture);
    EXPECT_EQ(m.baseColorTexture.texCoord, 0);
    EXPECT_EQ(m.metallicRoughnessTexture.texCoord, 1);
    EXPECT_EQ(m.baseColorTexture.texture->format(), TexelFormat::Srgb8);
    EXPECT_EQ(m.metallicRoughnessTexture.texture->format(), TexelFormat::Unorm8);
    EXPECT_TRUE(std::ranges::equal(m.baseColorTexture.texture->codes(0),
                                   m.metallicRoughnessTexture.texture->codes(0)));
    for (const Mesh& mesh : box.meshes) {
        EXPECT_EQ(mesh.uvs.size(), mesh.positions.size());
        EXPECT_EQ(mesh.uvs1.size(), mesh.positions.size());
        EXPECT_NE(mesh.uvs, mesh.uvs1);
    }
    // Shading reads the second set: without it (every uv1 at (0, 0)) the image changes.
    Scene framed = box, firstSetOnly = box;
    framed.setResolution(48, 48);
    firstSetOnly.setResolution(48, 48);
    for (Mesh& mesh : firstSetOnly.meshes) mesh.uvs1.assign(mesh.uvs1.size(), glm::vec2(0.0f));
    EXPECT_FALSE(sameBits(renderFrame(framed, 0, "presort-lf"),
                          renderFrame(firstSetOnly, 0, "presort-lf")));
}

// Unsupported features: left out with one warning, or refused when the frame would be wrong.
TEST_F(GltfTest, UnsupportedFeaturesWarnOrAreRefused) {
    const Scene skinned = loadScene((kModels / "simple_skin/simple_skin.gltf").string());
    ASSERT_EQ(skinned.warnings.size(), 1u);
    EXPECT_NE(skinned.warnings[0].find("skins"), std::string::npos);
    const auto refused = expectRefused;
    refused((kModels / "draco/2CylinderEngine.gltf").string(), "KHR_draco_mesh_compression");
    refused((kModels / "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb").string(), "not finite");
    refused((kModels / "MissingBin/BoxTextured.gltf").string(), "BoxTextured0.bin");
    std::ofstream(dir_ / "junk.glb") << "glTF\x02\0\0\0 not really";
    refused((dir_ / "junk.glb").string(), "junk.glb");

    // An export whose extras.oitref disagrees with its nodes, or is damaged.
    Scene scene = loadScene("three-objects");
    scene.setResolution(32, 32);
    GltfDocument doc;
    write(scene, 0, "x", &doc);
    Json g = doc.gltf;
    g["extras"]["oitref"]["draws"].erase(0);
    std::ofstream(dir_ / "x.gltf") << g.dump();
    refused((dir_ / "x.gltf").string(), "extras.oitref.draws");
    g = doc.gltf;
    g["extras"]["oitref"]["materials"][0]["model"] = "toon";
    std::ofstream(dir_ / "x.gltf") << g.dump();
    refused((dir_ / "x.gltf").string(), "extras.oitref.materials[0].model");
    refused((dir_ / "x.gltf").string() + ":camera=0", "x.gltf");
}

// Hand-edited files, as a tester from outside made them: members of the wrong type, lights out
// of glTF's ranges, degenerate nodes, a 5000-deep hierarchy, an export whose nodes were
// reordered: each is a SceneError naming the file, never a JSON exception or a wrong image.
TEST_F(GltfTest, MalformedFilesAreSceneErrors) {
    Scene scene = loadScene("many-lights");
    scene.setResolution(32, 32);
    GltfDocument doc;
    write(scene, 0, "b", &doc);
    Json plain = doc.gltf;
    plain.erase("extras");
    const auto refused = [&](const Json& g, const std::string& mentions) {
        std::ofstream(dir_ / "e.gltf") << g.dump();
        expectRefused((dir_ / "e.gltf").string(), mentions);
    };
    refused(Json::array(), "not a glTF document");
    Json g = plain;
    g["nodes"][0]["children"] = {"1"};
    refused(g, "nodes[0].children[0]: \"1\" is not an index");
    g = plain;
    g["cameras"][0]["type"] = 3;
    refused(g, "malformed glTF");
    Json& lights = plain["extensions"]["KHR_lights_punctual"]["lights"];
    ASSERT_FALSE(lights.empty());
    for (const auto& [key, value] : std::vector<std::pair<std::string, Json>>{
             {"intensity", -10}, {"intensity", "x"}, {"range", -1}, {"color", {1, -1, 0}}}) {
        g = plain;
        g["extensions"]["KHR_lights_punctual"]["lights"][0][key] = value;
        refused(g, "lights[0]");
    }
    g = plain;
    g["extensions"]["KHR_lights_punctual"]["lights"][0] = {
        {"type", "spot"}, {"spot", {{"innerConeAngle", 0.6}, {"outerConeAngle", 0.5}}}};
    refused(g, "Cone");  // Assimp's validation refuses it before oitref's check does
    g["extensions"]["KHR_lights_punctual"]["lights"][0] = {{"type", "area"}};
    refused(g, "Light");  // Assimp reads an unknown type as a spot without its parameters
    g = plain;
    const std::size_t lightNode = g["nodes"].size() - 1;
    g["nodes"][lightNode]["matrix"] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    refused(g, "degenerate");
    g = plain;
    for (Json& n : g["nodes"])
        if (n.contains("camera")) n["matrix"] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    refused(g, "singular");
    g = plain;
    g["extensionsRequired"] = {{"a", 1}};
    refused(g, "extensionsRequired: expected a list");
    // A chain of 5000 nodes: refused before Assimp recurses through it.
    g = plain;
    const std::size_t first = g["nodes"].size();
    for (std::size_t i = 0; i < 5000; ++i)
        g["nodes"].push_back(i + 1 < 5000 ? Json{{"children", {first + i + 1}}} : Json::object());
    g["scenes"][0]["nodes"].push_back(first);
    refused(g, "deeper than 1000 levels");
    // The export with two of its draws' nodes swapped: extras.oitref no longer matches.
    g = doc.gltf;
    std::swap(g["scenes"][0]["nodes"][0], g["scenes"][0]["nodes"][1]);
    refused(g, "extras.oitref.draws[0]");
}

// A projection glTF cannot express (off-axis) gets no glTF camera; frame.json has it exactly.
TEST_F(GltfTest, OffAxisProjectionsHaveNoGltfCamera) {
    Scene scene = loadScene("three-objects");
    scene.setResolution(32, 32);
    scene.camera.explicitMatrices = true;
    scene.camera.viewFromWorld = scene.view(0).viewFromWorld;
    scene.camera.clipFromView = scene.view(0).clipFromView;
    scene.camera.clipFromView[2][0] = 0.4f;
    GltfDocument doc;
    const fs::path file = write(scene, 0, "o", &doc);
    EXPECT_FALSE(doc.gltf.contains("cameras"));
    EXPECT_EQ(doc.frame["camera"]["clip_from_view"][8].get<double>(), double(0.4f));
    EXPECT_TRUE(sameBits(renderFrame(scene, 0, "presort-lf"),
                         renderFrame(loadScene(file.string()), 0, "presort-lf")));
}

}  // namespace
}  // namespace oitref
