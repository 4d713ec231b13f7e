// Loading JSON scene files: what valid ones give, the errors bad ones get (naming file, key or
// line), parameters, unknown scenes and the scene directory.
#include "temp_scene_dir.h"

#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>

namespace oitref {
namespace {

using test::TempSceneDir;

// A valid minimal scene; tests splice one bad piece into it.
std::string sceneWith(const std::string& camera, const std::string& materials,
                      const std::string& objects) {
    return "{\"camera\": {" + camera + "}, \"materials\": {" + materials + "}, \"objects\": [" +
           objects + "]}";
}

const std::string kTriangle = R"({"name": "t", "material": "m",
    "mesh": {"positions": [0,0,0, 1,0,0, 0,1,0], "indices": [0,1,2]}})";
const std::string kModels = "/usr/share/assimp/models/glTF2/";

// An object with material "m" and the given mesh object.
std::string objectWithMesh(const std::string& mesh) {
    return R"({"material": "m", "mesh": )" + mesh + "}";
}
const std::string kMaterial = R"("m": {"model": "unlit", "alpha": 0.5})";

// The message of the SceneError that loading `file` throws; fails the test if none is thrown.
std::string errorOf(const std::filesystem::path& file,
                    const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
    try {
        loadSceneFile(file, overrides);
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no SceneError for " << file;
    return {};
}

void expectMentions(const std::string& message, std::initializer_list<std::string> parts) {
    for (const std::string& p : parts)
        EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' missing in: " << message;
}

TEST(SceneLoader, MinimalSceneLoads) {
    TempSceneDir dir;
    const Scene s = loadSceneFile(dir.write("ok.json", sceneWith("", kMaterial, kTriangle)));
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.name, "ok");
    EXPECT_EQ(s.camera.width, 1024);
}

// Seed 000's materials and lights: the physically based model, the lens / depth fade-out and
// Fresnel alpha programs, and spot lights.
TEST(SceneLoader, ReadsPbrMaterialsAlphaProgramsAndSpotLights) {
    TempSceneDir dir;
    const std::string materials =
        R"("m": {"model": "pbr", "color": [0.5, 0.6, 0.7], "roughness": 0.3, "metallic": 1,
                 "alpha": {"kind": "lens-depth-fade", "value": 0.7, "center": [10, 20],
                           "radius": 30, "fade_distance": 0.5}},
           "f": {"model": "pbr", "alpha": {"kind": "fresnel", "value": 0.1}})";
    std::string text = sceneWith(R"("width": 100, "height": 80)", materials, kTriangle);
    text.pop_back();
    text += R"(, "lights": {"spot": [{"position": [0, 3, 0], "direction": [0, -2, 0],
        "range": 5, "inner_deg": 10, "outer_deg": 20, "intensity": 4}]}})";
    const Scene s = loadSceneFile(dir.write("pbr.json", text));
    const PbrMaterial& m = std::get<PbrMaterial>(s.materials[0]);
    EXPECT_EQ(m.roughness, 0.3f);
    EXPECT_EQ(m.metallic, 1.0f);
    EXPECT_EQ(m.alpha.kind, AlphaProgram::Kind::LensDepthFade);
    EXPECT_EQ(m.alpha.lensCenter, glm::vec2(10, 20));
    EXPECT_EQ(m.alpha.fadeDistance, 0.5f);
    EXPECT_EQ(std::get<PbrMaterial>(s.materials[1]).alpha.kind, AlphaProgram::Kind::Fresnel);
    ASSERT_EQ(s.lights.spots.size(), 1u);
    EXPECT_EQ(s.lights.spots[0].direction, glm::vec3(0, -1, 0));
    EXPECT_NEAR(s.lights.spots[0].cosOuter, std::cos(glm::radians(20.0f)), 1e-7f);
    std::string cone = sceneWith("", kMaterial, kTriangle);
    cone.pop_back();
    cone += R"(, "lights": {"spot": [{"position": [0, 0, 0], "direction": [0, 0, -1],
        "inner_deg": 30, "outer_deg": 20}]}})";
    expectMentions(errorOf(dir.write("cone.json", cone)), {"lights.spot[0]", "inner_deg"});
    expectMentions(
        errorOf(dir.write("model.json", sceneWith("", R"("m": {"model": "ggx"})", kTriangle))),
        {"materials.m.model", "\"pbr\""});
}

TEST(SceneLoader, MalformedJsonNamesFileAndLine) {
    TempSceneDir dir;
    const auto file = dir.write("bad.json", "{\n  \"camera\": {\n    \"width\": 10,\n  }\n}\n");
    expectMentions(errorOf(file), {file.string() + ":4:", "malformed JSON"});
}

TEST(SceneLoader, UnknownKeyNamesKeyAndFile) {
    TempSceneDir dir;
    const auto file = dir.write(
        "typo.json", sceneWith("", kMaterial,
                               kTriangle + "," + kTriangle + "," +
                                   R"({"material": {"model": "lambert", "colour": [1,0,0]},
                          "mesh": {"generator": "quad"}})"));
    expectMentions(errorOf(file), {file.string(), "objects[2].material.colour", "unknown key"});
}

TEST(SceneLoader, WrongTypeNamesKeyAndType) {
    TempSceneDir dir;
    const auto file = dir.write("type.json", sceneWith(R"("width": "wide")", kMaterial, kTriangle));
    expectMentions(errorOf(file), {file.string(), "camera.width", "expected an integer"});
    const auto file2 =
        dir.write("type2.json", sceneWith("", R"("m": {"color": [1, 0]})", kTriangle));
    expectMentions(errorOf(file2), {"materials.m.color", "3 numbers"});
}

TEST(SceneLoader, MissingMeshFileIsAnError) {
    TempSceneDir dir;
    const auto file = dir.write(
        "missing.json",
        sceneWith("", kMaterial, R"({"material": "m", "mesh": {"file": "nowhere/gone.ply"}})"));
    expectMentions(errorOf(file), {"objects[0].mesh.file", "gone.ply", "no such mesh file"});
}

// A sample beside the scene that names it (a mesh file must lie beside its scene).
void copySample(const TempSceneDir& dir, const std::string& sample) {
    for (const auto& e : std::filesystem::directory_iterator(kModels + sample))
        std::filesystem::copy_file(e.path(), dir.path() / e.path().filename());
}

TEST(SceneLoader, AssimpIndexOutOfRangeIsAnError) {
    TempSceneDir dir;
    copySample(dir, "IndexOutOfRange");
    const auto file =
        dir.write("ior.json",
                  sceneWith("", kMaterial, objectWithMesh(R"({"file": "IndexOutOfRange.gltf"})")));
    expectMentions(errorOf(file), {"IndexOutOfRange.gltf", "out-of-range"});
}

TEST(SceneLoader, AssimpInfinitePositionsAreAnError) {
    TempSceneDir dir;
    copySample(dir, "BoxWithInfinites-glTF-Binary");
    const auto file =
        dir.write("inf.json",
                  sceneWith("", kMaterial, objectWithMesh(R"({"file": "BoxWithInfinites.glb"})")));
    expectMentions(errorOf(file), {"BoxWithInfinites.glb", "not finite"});
}

TEST(SceneLoader, NaNPositionInlineIsAnError) {
    // JSON has no NaN literal; 1e39 is finite in JSON and infinite as a float.
    TempSceneDir dir;
    const auto file =
        dir.write("nan.json",
                  sceneWith("", kMaterial,
                            objectWithMesh(
                                R"({"positions": [0,0,0, 1e39,0,0, 0,1,0], "indices": [0,1,2]})")));
    expectMentions(errorOf(file), {"objects[0].mesh.positions[3]", "float range"});
}

TEST(SceneLoader, IndexOutOfRangeInlineIsAnError) {
    TempSceneDir dir;
    const auto file = dir.write(
        "index.json",
        sceneWith("", kMaterial,
                  objectWithMesh(R"({"positions": [0,0,0, 1,0,0, 0,1,0], "indices": [0,1,3]})")));
    expectMentions(errorOf(file), {"objects[0].mesh", "index 3", "out of range"});
}

TEST(SceneLoader, ZeroTriangleMeshIsAnError) {
    TempSceneDir dir;
    const auto file =
        dir.write("empty.json",
                  sceneWith("", kMaterial,
                            R"({"material": "m", "mesh": {"positions": [0,0,0], "indices": []}})"));
    expectMentions(errorOf(file), {"objects[0].mesh", "no triangles"});
}

TEST(SceneLoader, ZeroAndAbsurdResolutionAreErrors) {
    TempSceneDir dir;
    expectMentions(
        errorOf(dir.write("zero.json", sceneWith(R"("width": 0)", kMaterial, kTriangle))),
        {"camera.width", "outside [1, 16384]"});
    expectMentions(
        errorOf(dir.write("huge.json", sceneWith(R"("height": 1000000)", kMaterial, kTriangle))),
        {"camera.height", "outside [1, 16384]"});
}

TEST(SceneLoader, NearNotBelowFarIsAnError) {
    TempSceneDir dir;
    expectMentions(
        errorOf(dir.write("nf.json", sceneWith(R"("near": 5, "far": 5)", kMaterial, kTriangle))),
        {"camera", "near", "less than far"});
}

TEST(SceneLoader, UnknownMaterialIsAnError) {
    TempSceneDir dir;
    const auto file =
        dir.write("mat.json", sceneWith("", kMaterial,
                                        R"({"material": "glass", "mesh": {"generator": "quad"}})"));
    expectMentions(errorOf(file), {"objects[0].material", "unknown material \"glass\"", "m"});
}

TEST(SceneLoader, UnknownGeneratorIsAnError) {
    TempSceneDir dir;
    const auto file =
        dir.write("gen.json",
                  sceneWith("", kMaterial, R"({"material": "m", "mesh": {"generator": "torus"}})"));
    expectMentions(errorOf(file), {"objects[0].mesh.generator", "torus", "sphere"});
}

TEST(SceneLoader, ParametersSubstituteAndOverride) {
    TempSceneDir dir;
    const auto file = dir.write("p.json", R"({
        "parameters": {"alpha": 0.5, "size": 256, "model": "unlit", "two_sided": false},
        "camera": {"width": "$size", "height": "$size"},
        "materials": {"m": {"model": "$model", "alpha": "$alpha", "two_sided": "$two_sided"}},
        "objects": [{"material": "m", "mesh": {"generator": "quad"}}]})");
    const Scene def = loadSceneFile(file);
    EXPECT_EQ(def.camera.width, 256);
    EXPECT_EQ(base(def.materials[0]).alpha.value, 0.5f);
    EXPECT_EQ(base(def.materials[0]).cull, CullMode::Back);
    const Scene set = loadSceneFile(
        file, {{"alpha", "0.25"}, {"size", "64"}, {"model", "lambert"}, {"two_sided", "true"}});
    EXPECT_EQ(set.camera.height, 64);
    EXPECT_EQ(base(set.materials[0]).alpha.value, 0.25f);
    EXPECT_EQ(base(set.materials[0]).cull, CullMode::None);
    EXPECT_TRUE(std::holds_alternative<LambertMaterial>(set.materials[0]));
    // Through a spec, as the command line passes it.
    const Scene viaSpec = loadScene(file.string() + ":alpha=0.75");
    EXPECT_EQ(base(viaSpec.materials[0]).alpha.value, 0.75f);
}

TEST(SceneLoader, ArrayParametersKeepTheirCommas) {
    const Scene s = loadScene("hairball:count=20,eye=[0,0,0.3],alpha=0.2");
    EXPECT_EQ(s.camera.pose.eye, glm::vec3(0.0f, 0.0f, 0.3f));
    EXPECT_EQ(base(s.materials.at(0)).alpha.value, 0.2f);
}

TEST(SceneLoader, UnknownParameterIsAnErrorNamingIt) {
    TempSceneDir dir;
    const auto file = dir.write("p.json", R"({"parameters": {"alpha": 0.5},
        "materials": {"m": {"alpha": "$alpha"}},
        "objects": [{"material": "m", "mesh": {"generator": "quad"}}]})");
    expectMentions(errorOf(file, {{"beta", "1"}}), {"'beta'", "unknown parameter", "alpha"});
    expectMentions(errorOf(file, {{"alpha", "x"}}), {"'alpha'", "expected a finite number"});
    const auto unset = dir.write("q.json", R"({"materials": {"m": {"alpha": "$gamma"}},
        "objects": [{"material": "m", "mesh": {"generator": "quad"}}]})");
    expectMentions(errorOf(unset), {"materials.m.alpha", "$gamma"});
}

TEST(SceneLoader, InlineMeshRoundTrips) {
    TempSceneDir dir;
    const auto file = dir.write("inline.json", sceneWith("", kMaterial, R"({
        "material": "m", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1],
        "mesh": {"positions": [0,0,0, 1,0,0, 0,1,0, 1,1,0.5], "indices": [0,1,2, 2,1,3],
                 "normals": [0,0,1, 0,0,1, 0,0,1, 0,0,1], "uvs": [0,0, 1,0, 0,1, 1,1]}})"));
    const Scene s = loadSceneFile(file);
    ASSERT_EQ(s.objects.size(), 1u);
    const Mesh& m = s.meshes.at(s.objects[0].mesh);
    ASSERT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.positions[3], glm::vec3(1, 1, 0.5f));
    EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
    EXPECT_EQ(m.normals.size(), 4u);
    EXPECT_EQ(m.uvs[3], glm::vec2(1, 1));
    // Column-major: the fourth column is the translation.
    EXPECT_EQ(s.objects[0].worldFromObject[3], glm::vec4(5, 6, 7, 1));
}

TEST(SceneLoader, CameraBackgroundLightsAndPathAreRead) {
    TempSceneDir dir;
    const auto file = dir.write("full.json", R"({
        "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov_y_deg": 60, "near": 0.5,
                   "far": 20, "width": 320, "height": 240},
        "background": [1, 0.5, 0, 0.5],
        "materials": {"m": {"model": "blinn-phong", "shininess": 16, "cull": "front",
                            "alpha": {"kind": "view-depth-fade", "near_depth": 1,
                                      "far_depth": 9, "near_alpha": 1, "far_alpha": 0}},
                      "l": {"model": "unlit", "alpha": {"kind": "lens", "radius": 30}}},
        "objects": [{"material": "m", "transform": {"translate": [1, 2, 3], "scale": 2},
                     "mesh": {"generator": "sphere", "lat_segments": 4, "lon_segments": 6}}],
        "lights": {"ambient": [0.1, 0.1, 0.1],
                   "point": [{"position": [0, 5, 0], "intensity": 10, "range": 20}],
                   "directional": [{"direction": [0, -1, 0]}]},
        "camera_path": {"pan": {"step_deg": 5, "frames": 8}}})");
    const Scene s = loadSceneFile(file);
    EXPECT_EQ(s.camera.fovYDegrees, 60.0f);
    EXPECT_EQ(s.background, glm::vec4(0.5f, 0.25f, 0.0f, 0.5f));  // premultiplied
    const auto& m = std::get<BlinnPhongMaterial>(s.materials[0]);
    EXPECT_EQ(m.cull, CullMode::Front);
    EXPECT_EQ(m.alpha.kind, AlphaProgram::Kind::ViewDepthFade);
    EXPECT_EQ(m.alpha.farDepth, 9.0f);
    const auto& l = std::get<UnlitMaterial>(s.materials[1]);
    EXPECT_EQ(l.alpha.kind, AlphaProgram::Kind::ScreenLens);
    EXPECT_EQ(l.alpha.lensCenter, glm::vec2(160, 120));  // defaults to the viewport centre
    EXPECT_EQ(s.objects[0].worldFromObject[3], glm::vec4(1, 2, 3, 1));
    EXPECT_EQ(s.objects[0].worldFromObject[0][0], 2.0f);
    ASSERT_EQ(s.lights.points.size(), 1u);
    EXPECT_EQ(s.lights.points[0].range, 20.0f);
    ASSERT_EQ(s.lights.directionals.size(), 1u);
    ASSERT_EQ(s.frameCount(), 8);
    // The pan starts at the camera and turns 5 degrees a frame about the target.
    EXPECT_NEAR(glm::distance(s.cameraPath[0].eye, glm::vec3(0, 0, 5)), 0.0f, 1e-5f);
    const glm::vec3 e1 = s.cameraPath[1].eye;
    EXPECT_NEAR(std::atan2(e1.x, e1.z), glm::radians(5.0f), 1e-5f);
    EXPECT_NEAR(glm::length(e1), 5.0f, 1e-5f);
}

TEST(SceneLoader, UnknownSceneNameListsKnownScenes) {
    try {
        loadScene("no-such-scene");
        FAIL() << "no error";
    } catch (const SceneError& e) {
        expectMentions(e.what(), {"no-such-scene", "planes", "three-objects"});
    }
}

TEST(SceneLoader, SceneDirectoryFollowsEnvironment) {
    TempSceneDir dir;
    dir.write("mine.json", R"({"summary": "a test scene",
        "materials": {"m": {}}, "objects": [{"material": "m", "mesh": {"generator": "box"}}]})");
    ::setenv("OITREF_SCENE_DIR", dir.path().c_str(), 1);
    const std::filesystem::path found = sceneDirectory();
    const Scene s = loadScene("mine");
    const std::vector<SceneListing> list = listScenes();
    ::unsetenv("OITREF_SCENE_DIR");
    EXPECT_EQ(found, dir.path());
    EXPECT_EQ(s.objects.size(), 1u);
    ASSERT_EQ(list.size(), 4u);  // planes, soup, many-lights, mine
    EXPECT_EQ(list[3].name, "mine");
    EXPECT_EQ(list[3].summary, "a test scene");
}

}  // namespace
}  // namespace oitref
