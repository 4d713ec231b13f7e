// glTF files built to break the loader (scenes/gltf_file.h): node graphs that crash or explode
// Assimp (cycles no scene reaches, shared children, deep chains, roots with parents), GLB
// containers whose lengths lie, buffers that lie about their size or live outside the file's
// folder (.., absolute, schemes, percent-encoded escapes, links out, FIFOs, devices), numbers
// beyond the specification's ranges, and files with nothing to draw. Each is refused with a
// SceneError naming the file and the key; a well-formed quad beside them loads.
#include "scenes/scene_loader.h"
#include "tests/support/gltf_builder.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <random>
#include <sys/stat.h>
#include <tuple>

namespace oitref {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

ordered_json quad(const std::optional<std::string>& uri) {
    return test::quadGltf(uri);
}
std::string glb(const ordered_json& json, const std::string& bin,
                std::optional<std::uint32_t> length = std::nullopt) {
    return test::glbContainer(json, bin, length);
}
using test::base64;
using test::quadBytes;
using test::u32;

class GltfHostile : public testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() /
                ("oitref-gltf-hostile-" + std::to_string(std::random_device{}()));
        dir_ = root_ / "models";
        fs::create_directories(dir_);
        fs::create_directories(root_ / "outside");
        write(dir_ / "quad.bin", quadBytes());
        write(root_ / "outside" / "secret.bin", quadBytes());
    }
    void TearDown() override { fs::remove_all(root_); }

    static void write(const fs::path& file, const std::string& bytes) {
        std::ofstream(file, std::ios::binary) << bytes;
    }
    // Loads `bytes` as dir_/NAME and expects a refusal naming the file and mentioning
    // `mentions`.
    void refused(const std::string& name, const std::string& bytes,
                 const std::string& mentions) const {
        write(dir_ / name, bytes);
        try {
            loadScene((dir_ / name).string());
            ADD_FAILURE() << name << " loaded; expected: " << mentions;
        } catch (const SceneError& e) {
            const std::string m = e.what();
            EXPECT_EQ(m.rfind((dir_ / name).string() + ":", 0), 0u) << m;
            EXPECT_NE(m.find(mentions), std::string::npos) << m << "\nexpected: " << mentions;
            EXPECT_EQ(m.find('\n'), std::string::npos) << m;
        }
    }
    void refused(const ordered_json& g, const std::string& mentions) const {
        refused("q.gltf", g.dump(), mentions);
    }
    fs::path root_, dir_;
};

TEST_F(GltfHostile, TheQuadLoadsAsTextAsDataAndAsBinary) {
    for (const auto& [name, bytes] : std::vector<std::pair<std::string, std::string>>{
             {"file.gltf", quad("quad.bin").dump()},
             {"data.gltf",
              quad("data:application/octet-stream;base64," + base64(quadBytes())).dump()},
             {"bin.glb", glb(quad(std::nullopt), quadBytes())}}) {
        write(dir_ / name, bytes);
        const Scene s = loadScene((dir_ / name).string());
        EXPECT_EQ(s.objects.size(), 1u) << name;
        EXPECT_EQ(s.meshes.at(0).triangleCount(), 2u) << name;
    }
}

// glTF 2.0 "Nodes and Hierarchy": disjoint strict trees, found broken from every node.
TEST_F(GltfHostile, NodeGraphsThatAreNotTreesAreRefused) {
    ordered_json g = quad("quad.bin");
    // The reported crash: a cycle no scene reaches, one of its nodes parenting a long chain
    // whose top is the scene's root (Assimp overflowed its stack at 100,000 nodes; accepted the
    // cycle at 5,000).
    g["nodes"] = {{{"children", {1}}}, {{"children", {0, 2}}}};
    for (int i = 2; i < 50'000; ++i)
        g["nodes"].push_back(i + 1 < 50'000 ? ordered_json{{"children", {i + 1}}}
                                            : ordered_json{{"mesh", 0}});
    g["scenes"][0]["nodes"] = {2};
    refused(g, "nodes[0]: its ancestors form a cycle");
    g = quad("quad.bin");
    g["nodes"] = {{{"children", {0}}, {"mesh", 0}}};
    refused(g, "nodes[0].children[0]: a node cannot be its own child");
    // A diamond 25 levels deep: 2^25 paths to the last node.
    g["nodes"] = ordered_json::array();
    for (int level = 0; level < 25; ++level) {
        g["nodes"].push_back({{"children", {2 * level + 1, 2 * level + 2}}});
        g["nodes"].push_back({{"children", {2 * level + 2}}});
    }
    g["nodes"].push_back({{"mesh", 0}});
    g["scenes"][0]["nodes"] = {0};
    refused(g, "nodes[2] is a child of nodes[0] already");
    // A chain one level too deep, and one just deep enough.
    for (const int depth : {1001, 1000}) {
        g["nodes"] = ordered_json::array();
        for (int i = 0; i < depth; ++i)
            g["nodes"].push_back(i + 1 < depth ? ordered_json{{"children", {i + 1}}}
                                               : ordered_json{{"mesh", 0}});
        g["scenes"][0]["nodes"] = {0};
        if (depth > 1000) {
            refused(g, "deeper than 1000 levels");
        } else {
            write(dir_ / "deep.gltf", g.dump());
            EXPECT_EQ(loadScene((dir_ / "deep.gltf").string()).objects.size(), 1u);
        }
    }
    g = quad("quad.bin");
    g["nodes"] = {{{"children", {1}}}, {{"mesh", 0}}};
    g["scenes"][0]["nodes"] = {0, 1};
    refused(g, "scenes[0].nodes[1]: nodes[1] is a child of nodes[0]");
    g["scenes"][0]["nodes"] = {0, 0};
    refused(g, "scenes[0].nodes[1]: nodes[0] is listed twice");
    for (const ordered_json& child :
         {ordered_json(7), ordered_json(-1), ordered_json(0.5), ordered_json("1")}) {
        g["nodes"] = {{{"children", {child}}}, {{"mesh", 0}}};
        g["scenes"][0]["nodes"] = {0};
        refused(g, "nodes[0].children[0]: " + child.dump() + " is not an index below 2");
    }
    g = quad("quad.bin");
    g["nodes"] = ordered_json::array();
    for (int i = 0; i < 100'001; ++i) g["nodes"].push_back(ordered_json::object());
    refused(g, "100001 nodes, more than the 100000");
    g = quad("quad.bin");
    g["nodes"][0]["mesh"] = 3;
    refused(g, "nodes[0].mesh: 3 is not an index below 1");
}

// glTF 2.0 "GLB File Format Specification": every length agrees with the file.
TEST_F(GltfHostile, GlbContainersWhoseLengthsLieAreRefused) {
    const ordered_json g = quad(std::nullopt);
    refused("a.glb", glb(g, quadBytes(), 0xFFFFFFFFu), "the header gives a length of 4294967295");
    refused("b.glb", glb(g, quadBytes(), 40), "the header gives a length of 40");
    std::string cut = glb(g, quadBytes());
    cut.resize(cut.size() - 16);
    refused("c.glb", cut, "the header gives a length of");
    std::string lying = glb(g, quadBytes());
    const std::string bigger = u32(1u << 30);
    lying.replace(12, 4, bigger);  // the JSON chunk claims a GiB
    refused("d.glb", lying, "chunk 0 claims 1073741824 bytes");
    ordered_json big = g;
    big["buffers"][0]["byteLength"] = 1ull << 31;
    refused("e.glb", glb(big, quadBytes()),
            "buffers[0]: byteLength 2147483648 is more than the 60 bytes of the BIN chunk");
    refused("f.glb", glb(g, ""), "buffers[0]: no uri, and it is not the first buffer of a GLB");
    std::string version = glb(g, quadBytes());
    version.replace(4, 4, u32(1));
    refused("g.glb", version, "version 1, not 2");
    refused("h.glb", "glTF" + u32(2), "the header is cut short");
}

TEST_F(GltfHostile, BuffersHoldWhatTheySay) {
    ordered_json g = quad("quad.bin");
    g["buffers"][0]["byteLength"] = 61;
    refused(g, "buffers[0]: byteLength 61 is more than the 60 bytes of its file");
    g = quad("data:application/octet-stream;base64," + base64(quadBytes().substr(0, 30)));
    refused(g, "byteLength 60 is more than the 30 bytes of its data URI");
    g = quad("quad.bin");
    g["bufferViews"][1]["byteOffset"] = 50;
    refused(g, "bufferViews[1]: bytes 50 to 62 lie beyond buffers[0]'s 60");
    g["bufferViews"][1]["byteOffset"] = 1ull << 63;
    refused(g, "bufferViews[1]: bytes");
    g = quad("quad.bin");
    g["buffers"][0].erase("byteLength");
    refused(g, "buffers[0]: no byteLength");
    g = quad("missing.bin");
    refused(g, "no such buffer");
}

// glTF 2.0 "Accessors" and "Meshes": each element within its view, computed without wrapping;
// enough indices for the primitive's mode. The fuzzer found an offset near 2^64 read before the
// buffer, a loop of one index asserting in Assimp, and strips of fewer than three counting
// 2^32 - 1 faces.
TEST_F(GltfHostile, AccessorsAndPrimitivesHoldWhatTheirModesNeed) {
    ordered_json g = quad("quad.bin");
    g["accessors"][0]["byteOffset"] = 18446744073709551604ull;
    refused(g, "accessors[0]: 4 elements of 12 bytes from byte 18446744073709551604 (stride 12) "
               "reach beyond bufferViews[0]'s 48 bytes");
    g = quad("quad.bin");
    g["accessors"][0]["byteOffset"] = 4;
    refused(g, "accessors[0]: 4 elements of 12 bytes from byte 4");
    g = quad("quad.bin");
    g["bufferViews"][0]["byteStride"] = 16;
    refused(g, "(stride 16) reach beyond bufferViews[0]'s 48 bytes");
    g = quad("quad.bin");
    g["accessors"][0]["count"] = 0;
    refused(g, "accessors[0].count: 0 is not a whole number >= 1");
    g = quad("quad.bin");
    g["accessors"][0]["type"] = "VEC5";
    refused(g, "accessors[0].type: expected SCALAR");
    g = quad("quad.bin");
    g["accessors"][1]["componentType"] = 5124;  // a 32-bit signed int: not glTF's
    refused(g, "accessors[1].componentType");
    g = quad("quad.bin");
    g["accessors"][0]["sparse"] = {{"count", 1}};
    refused(g, "accessors[0].sparse: sparse accessors are not read");
    g = quad("quad.bin");
    g["accessors"].push_back({{"componentType", 5126}, {"count", 1ull << 40}, {"type", "MAT4"}});
    refused(g, "accessors[2]: 1099511627776 elements of zeros need more than the memory");
    // A matrix's columns start on 4-byte boundaries: a MAT2 of bytes takes 8, not 4.
    g = quad("quad.bin");
    g["accessors"].push_back(
        {{"bufferView", 1}, {"componentType", 5121}, {"count", 2}, {"type", "MAT2"}});
    refused(g, "accessors[2]: 2 elements of 8 bytes from byte 0 (stride 8) reach beyond "
               "bufferViews[1]'s 12 bytes");
    // Indices for each mode: too few, or not in whole primitives, are refused; enough of them
    // for lines load and then draw nothing.
    for (const auto& [mode, count, outcome] : std::vector<std::tuple<int, int, std::string>>{
             {2, 1, "1 indices cannot make primitives of mode 2"},
             {5, 1, "1 indices cannot make primitives of mode 5"},
             {6, 2, "2 indices cannot make primitives of mode 6"},
             {4, 5, "5 indices cannot make primitives of mode 4"},
             {1, 3, "3 indices cannot make primitives of mode 1"},
             {3, 0, "accessors[1].count: 0 is not a whole number >= 1"},
             {2, 2, "nothing to draw"},
             {5, 3, ""},
             {6, 3, ""}}) {
        g = quad("quad.bin");
        g["meshes"][0]["primitives"][0]["mode"] = mode;
        g["accessors"][1]["count"] = count;
        if (outcome.empty()) {
            const std::string name = "mode" + std::to_string(mode) + ".gltf";
            write(dir_ / name, g.dump());
            EXPECT_EQ(loadScene((dir_ / name).string()).meshes.at(0).triangleCount(), 1u) << name;
        } else {
            refused(g, outcome);
        }
    }
    g = quad("quad.bin");
    g["meshes"][0]["primitives"][0]["mode"] = 9;
    refused(g, "meshes[0].primitives[0].mode: 9 is not a mode");
}

// Every file a URI names lies inside the file's folder, links resolved, whether it exists or
// not; and it is a regular file.
TEST_F(GltfHostile, UrisCannotLeaveTheFilesFolder) {
    fs::create_symlink("../outside/secret.bin", dir_ / "link-out.bin");
    fs::create_directory_symlink("../outside", dir_ / "dir-out");
    fs::create_symlink("/dev/zero", dir_ / "zero.bin");
    ASSERT_EQ(::mkfifo((dir_ / "fifo.bin").c_str(), 0600), 0);
    for (const std::string& uri : std::vector<std::string>{
             "../outside/secret.bin", "../../../../../../../../etc/passwd", "/etc/passwd",
             (root_ / "outside" / "secret.bin").string(), "link-out.bin", "dir-out/secret.bin",
             "%2e%2e/outside/secret.bin", "..%2Foutside%2Fsecret.bin", "zero.bin", "/dev/zero",
             "../outside/absent.bin"})
        refused(quad(uri), "buffers[0].uri: the buffer '");
    for (const std::string& uri :
         std::vector<std::string>{"file:///etc/passwd", "http://example.com/quad.bin",
                                  "//example.com/quad.bin", "FILE:quad.bin"})
        refused(quad(uri), "only relative file names and data: URIs are read");
    refused(quad("fifo.bin"), "is a FIFO (named pipe); the buffer must be a regular file");
    refused(quad("%zz.bin"), "a % not followed by two hex digits");
    write(dir_ / "a b.bin", quadBytes());
    write(dir_ / "q.gltf", quad("a%20b.bin").dump());
    EXPECT_EQ(loadScene((dir_ / "q.gltf").string()).objects.size(), 1u) << "percent-decoded";
    ordered_json g = quad("quad.bin");
    g["images"] = {{{"uri", "../outside/secret.png"}}};
    refused(g, "images[0].uri: the image '../outside/secret.png' lies outside");
}

// glTF 2.0 "Materials" and KHR_lights_punctual give the ranges; what passes them must still
// shade finite radiance.
TEST_F(GltfHostile, NumbersBeyondTheirRangesAreRefused) {
    ordered_json g = quad("quad.bin");
    g["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1e39, 1, 1, 0.5};
    refused(g,
            "materials[0].pbrMetallicRoughness.baseColorFactor[0]: 1e+39 is outside glTF's [0, 1]");
    g = quad("quad.bin");
    g["materials"][0]["emissiveFactor"] = {0, 1.5, 0};
    refused(g, "materials[0].emissiveFactor[1]: 1.5 is outside glTF's [0, 1]");
    g = quad("quad.bin");
    g["materials"][0]["pbrMetallicRoughness"]["metallicFactor"] = -0.5;
    refused(g, "metallicFactor: -0.5 is outside");
    g = quad("quad.bin");
    g["nodes"][0]["matrix"] = {1e39, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    refused(g, "nodes[0].matrix[0]: 1e+39 is outside float's range");
    refused("big.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [{\"matrix\": [1e400]}]}",
            "nodes[0].matrix[0]: the number 1e400 is beyond the range of a double");
    g = quad("quad.bin");
    g["extensionsUsed"] = {"KHR_lights_punctual"};
    g["extensions"]["KHR_lights_punctual"]["lights"] = {
        {{"type", "point"}, {"color", {1, 1, 2}}, {"intensity", 1}}};
    g["nodes"].push_back(
        {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}, {"translation", {0, 0, 2}}});
    g["scenes"][0]["nodes"].push_back(1);
    refused(g, "lights[0].color[2]: 2 is outside [0, 1]");
    g["extensions"]["KHR_lights_punctual"]["lights"][0]["color"] = {1, 1, 1};
    g["extensions"]["KHR_lights_punctual"]["lights"][0]["intensity"] = 1e39;
    refused(g, "lights[0].intensity: 1e+39 is outside");
    // Within every range, yet a point light this bright could shade beyond float.
    g["extensions"]["KHR_lights_punctual"]["lights"][0]["intensity"] = 1e29;
    refused(g, "under the scene's lights its radiance could reach");
}

TEST_F(GltfHostile, FilesWithNothingToDrawAreRefused) {
    ordered_json g = quad("quad.bin");
    g["meshes"][0]["primitives"][0]["mode"] = 0;  // points
    g["meshes"][0]["primitives"][0].erase("indices");
    refused(g, "nothing to draw: the scene's meshes hold only points and lines");
    g = quad("quad.bin");
    g["nodes"][0].erase("mesh");
    refused(g, "scenes[0]: nothing to draw: no node of the scene has a mesh");
    g["scenes"] = ordered_json::array();
    g.erase("scene");
    refused(g, "scenes: nothing to draw: the file has no scene");
    g = quad("quad.bin");
    g["nodes"][0]["scale"] = {0, 0, 0};
    refused(g, "its transform is singular");
    g = quad("quad.bin");
    g["nodes"][0]["matrix"] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
    refused(g, "its transform is singular");
}

// The files of tests/scenes/regressions/, as they were reported.
TEST(GltfRegression, ReportedFilesStayRefused) {
    const fs::path folder = fs::path(OITREF_SOURCE_DIR) / "tests" / "scenes" / "regressions";
    for (const auto& [file, mentions] : std::vector<std::pair<std::string, std::string>>{
             {"gltf-buffer-outside/scene/models/leak.gltf",
              "buffers[0].uri: the buffer '../../outside/secret.txt' lies outside"},
             {"gltf-cycle-hides-chain.gltf", "nodes[0]: its ancestors form a cycle"}}) {
        try {
            loadScene((folder / file).string());
            ADD_FAILURE() << file << " loaded";
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace oitref
