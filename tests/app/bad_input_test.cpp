// Bad input as the command meets it, one case per defect found from outside by fuzzing and
// hand-made inputs (deep nesting, non-finite cameras and transforms, NaN options, broken and
// lying mesh files, absurd sizes, duplicate keys, empty scenes): each gives exit 2 and one
// line naming the problem, writes nothing, and is refused before the first render. Running out
// of memory is not bad input: exit 1.
#include "scenes/gltf_data.h"
#include "tests/support/canary_watch.h"
#include "tests/support/gltf_builder.h"
#include "tests/support/oitref_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <sys/stat.h>

namespace oitref {
namespace {

namespace fs = std::filesystem;

// A test file's text, made when its test runs. gtest builds every case of the table in every
// process it starts, whichever test that process runs: texts of a million objects or 100,000
// nodes made there cost each of the suite's 600 processes 0.6 s (2 s under AddressSanitizer).
class Content {
public:
    Content(std::string text) : make_([t = std::move(text)] { return t; }) {}
    Content(const char* text) : Content(std::string(text)) {}
    explicit Content(std::function<std::string()> make) : make_(std::move(make)) {}
    std::string operator()() const { return make_(); }

private:
    std::function<std::string()> make_;
};
template <class Make> Content lazily(Make make) {
    return Content(std::function<std::string()>(std::move(make)));
}

struct BadInput {
    std::string name;
    std::vector<std::pair<std::string, Content>> files;  // written into the test folder
    std::string args;                                    // {dir} stands for the test folder
    std::string mentions;                                // what the one line on stderr must say
    int exitCode = 2;
    std::string shellPrefix;                                 // e.g. a ulimit
    std::vector<std::pair<std::string, std::string>> links;  // name -> target ({dir} too)
    std::vector<std::string> fifos;                          // named pipes nobody writes to
};

std::ostream& operator<<(std::ostream& os, const BadInput& c) {
    return os << c.name;
}

const std::string kMaterial =
    R"("materials": {"m": {"model": "unlit", "color": [1, 0, 0], "alpha": 0.5, "two_sided": true}})";
const std::string kQuad = R"("objects": [{"material": "m", "mesh": {"generator": "quad"}}])";

Content nested(int depth) {
    return lazily([depth] {
        return "{\"note\":" + std::string(std::size_t(depth), '[') +
               std::string(std::size_t(depth), ']') + ",\"objects\":[]}";
    });
}
std::string withCamera(const std::string& camera) {
    return "{\"camera\": {" + camera + "}, " + kMaterial + ", " + kQuad + "}";
}
std::string withPath(const std::string& path) {
    return "{" + kMaterial + ", " + kQuad + ", \"camera_path\": " + path + "}";
}
std::string withObject(const std::string& object) {
    return "{" + kMaterial + ", \"objects\": [{\"material\": \"m\", " + object + "}]}";
}
std::string withMesh(const std::string& file) {
    return withObject("\"mesh\": {\"file\": \"" + file + "\"}");
}
BadInput command(std::string name, std::string args, std::string mentions, int exitCode = 2,
                 std::string shellPrefix = "") {
    BadInput c;
    c.name = std::move(name);
    c.args = std::move(args);
    c.mentions = std::move(mentions);
    c.exitCode = exitCode;
    c.shellPrefix = std::move(shellPrefix);
    return c;
}
BadInput withFile(BadInput c, std::string file, Content text) {
    c.files.emplace_back(std::move(file), std::move(text));
    return c;
}
BadInput withLink(BadInput c, std::string name, std::string target) {
    c.links.emplace_back(std::move(name), std::move(target));
    return c;
}
BadInput withFifo(BadInput c, std::string name) {
    c.fifos.push_back(std::move(name));
    return c;
}
BadInput scene(std::string name, Content text, std::string mentions) {
    BadInput c = command(std::move(name), "render --scene {dir}/s.json", std::move(mentions));
    c.files = {{"s.json", std::move(text)}};
    return c;
}
BadInput meshFile(std::string name, std::string file, Content text, std::string mentions) {
    BadInput c = scene(std::move(name), withMesh(file), std::move(mentions));
    c.files.emplace_back(std::move(file), std::move(text));
    return c;
}

const std::string kHuge = "[3e38,0,0,0, 0,3e38,0,0, 0,0,3e38,0, 0,0,0,1]";
const std::string kPlyHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 1\nproperty "
                               "list uchar int vertex_indices\nend_header\n";

const BadInput kCases[] = {
    // Issue 16, 1: nesting that overflowed the stack, in our substitution and in the parser.
    scene("Nested20000Levels", nested(20'000), "nested deeper than 100 levels"),
    scene("Nested200000Levels", nested(200'000), "nested deeper than 100 levels"),
    // 2: cameras and transforms that are not finite, singular or overflow.
    scene("EyeAndTargetOverflow", withCamera(R"("eye": [3e38, 0, 0], "target": [-3e38, 0, 0])"),
          "camera: the eye and the target must differ by a finite distance"),
    scene("FovTooSmall", withCamera(R"("fov_y_deg": 1e-40)"), "clip_from_view is not finite"),
    scene("ClipFromViewAllZeros",
          withCamera(R"("clip_from_view": [0,0,0,0, 0,0,0,0, 0,0,0,0, 0,0,0,0])"), "singular"),
    scene("ViewFromWorldHuge", withCamera("\"view_from_world\": " + kHuge), "not finite"),
    scene("ObjectMatrixOverflows",
          withObject("\"matrix\": " + kHuge + R"(, "mesh": {"generator": "quad", "size": 4})"),
          "objects[0] 'object0': its transform takes the mesh's positions beyond float range"),
    scene("ObjectScaleOverflows",
          withObject(R"("transform": {"scale": 1e38}, "mesh": {"generator": "quad", "size": 10})"),
          "beyond float range"),
    scene("CameraPathEyeOverflows",
          withPath(R"([{"eye": [0, 0, 3]}, {"eye": [3e38, 0, 0], "target": [-3e38, 0, 0]}])"),
          "camera_path[1]: the eye and the target must differ by a finite distance"),
    scene("CameraPathUpAlongTheView",
          withPath(R"([{"eye": [0, 0, 3]}, {"eye": [0, 3, 0], "up": [0, 1, 0]}])"),
          "camera_path[1]: up is parallel to the view direction"),
    scene("PanRadiusOverflows", withPath(R"({"pan": {"frames": 3, "radius": 3e38}})"),
          "frame 0: view_from_world is not finite"),
    // 8: duplicate keys and empty scenes.
    scene("DuplicateObjectsKey", "{" + kMaterial + ", " + kQuad + ", \"objects\": []}",
          "the key \"objects\" is given twice"),
    scene("NoObjects", "{" + kMaterial + ", \"objects\": []}", "no objects"),
    // Mesh files Assimp reads as nonsense, that lie about their size, or hold NaN.
    meshFile("OffOfPointsOnly", "invalid.off",
             "OFF\n3 4\n0.1 0.2 0.3\n0.2 0.3 0.4\n0.3 0.4 0.5\n0\n2\r20\n4\n", "degenerate"),
    meshFile("OffHeaderPromisingTerabytes", "huge.off",
             "OFF\n353535235358 6 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
             "the header declares 353535235358 vertices"),
    meshFile("PlyHeaderPromisingMore", "more.ply",
             "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\nproperty float x\n"
             "property float y\nproperty float z\nend_header\n",
             "the header declares 100000000 vertices"),
    meshFile("ObjNaNVertex", "nan.obj", "v 0 0 0\nv nan 1 0\nv 1 0 0\nf 1 2 3\n",
             "position 1 is not finite"),
    meshFile("PlyNaNVertex", "nan.ply", kPlyHeader + "0 0 0\nnan 1 0\n1 0 0\n3 0 1 2\n",
             "position 1 is not finite"),
    // Absurd sizes refused up front, with the figure.
    command("GeneratorBeyondMemory", "render --scene hairball:count=10000000",
            "960000000 triangles"),
    command("GeneratorBeyondUlimit", "render --scene hairball:count=100000",
            "of memory available allow", 2, "ulimit -v 2000000; "),
    // 3: numeric options fed NaN and infinities.
    command("ToleranceNaN",
            "validate --scene planes:order=f2b --strategy blend-unsorted --exact --tolerance nan",
            "--tolerance"),
    command("ToleranceInfinite", "validate --scene planes --strategy opaque --tolerance inf",
            "--tolerance"),
    // --tolerance is an alias of --fail, named so in the message.
    command("CompareToleranceNaN", "compare a.exr b.exr --tolerance nan", "--fail"),
    command("CompareFailInfinite", "compare a.exr b.exr --fail inf", "--fail"),
    command("CompareFailPercentNaN", "compare a.exr b.exr --failpercent nan", "--failpercent"),
    command("CompareWarnPercentOver", "compare a.exr b.exr --warnpercent 101", "--warnpercent"),
    command("CompareHardFailNegative", "compare a.exr b.exr --hardfail -1", "--hardfail"),
    command("CompareUnknownColorspace", "compare a.exr b.exr --input-colorspace rec2020",
            "--input-colorspace"),
    command("CompareUnknownAlpha", "compare a.exr b.exr --input-alpha associated", "--input-alpha"),
    command("ValidateMissingImage", "validate --scene planes --image missing.png",
            "missing.png: no such image file"),
    withFile(command("ValidateDamagedImage", "validate --scene planes --image {dir}/a.png",
                     "a.png: cannot read"),
             "a.png", std::string("\x89PNG\r\n\x1a\n", 8) + "not the rest of a PNG"),
    command("RenderDeepWithoutLists", "render --strategy wboit --deep", "--deep: wboit"),
    command("CompositeMissing", "composite missing.exr --out {dir}/o.exr",
            "missing.exr: no such image file"),
    command("CompositeOutNotExr", "composite missing.exr --out {dir}/o.png", "is written as EXR"),
    command("CompositeOutNoFolder", "composite missing.exr --out {dir}/none/o.exr", "no folder"),
    withFile(command("CompositeDamaged", "composite {dir}/deep.exr --out {dir}/o.exr",
                     "deep.exr: cannot read"),
             "deep.exr", "v/1\x01 not an EXR at all"),
    command("ValidateFailPercentNaN", "validate --scene planes --image a.png --failpercent nan",
            "--failpercent"),
    command("AbufferMbNaN", "render --strategy presort-lf --abuffer-mb nan", "--abuffer-mb"),
    command("AbufferMbInfinite", "render --strategy presort-lf --abuffer-mb inf", "--abuffer-mb"),
    command("SaturationNaN", "render --strategy presort-lf* --saturation nan", "--saturation"),
    command("SaturationMinusInfinity", "render --strategy presort-lf* --saturation -inf",
            "--saturation"),
    // 8: every strategy's options are checked before the first render.
    command("AbufferBudgetTooSmallForOneOfAll", "render --strategy all --abuffer-mb 1",
            "A-buffer budget of 1 MiB"),
    // Out of memory is a failure, not bad input.
    command("OutOfMemoryIsExitOne", "render --strategy presort-lf --abuffer-mb 4000",
            "out of memory", 1, "ulimit -v 800000; "),
};

// Issue 31: untrusted input stays contained. One row per class the outside probe found, most
// severe first; each also writes nothing beside its inputs and changes none of them.
std::string quadGltf(const std::string& uri) {
    return test::quadGltf(uri).dump();
}
// A glTF of the quad whose document `edit` changes; `edit` runs when the test does, so it
// captures by value.
template <class Edit> Content editedQuad(Edit edit) {
    return lazily([edit] {
        nlohmann::ordered_json g = test::quadGltf("q.bin");
        edit(g);
        return g.dump();
    });
}
// Nodes 0 and 1 in a cycle no scene reaches, node 1 parenting a chain of `chain` nodes whose top
// is the scene's root (the reported crash at 100,000).
Content cycleHidingChain(int chain) {
    return editedQuad([chain](nlohmann::ordered_json& g) {
        g["nodes"] = {{{"children", {1}}}, {{"children", {0, 2}}}};
        for (int i = 2; i < chain + 2; ++i)
            g["nodes"].push_back(i + 1 < chain + 2 ? nlohmann::ordered_json{{"children", {i + 1}}}
                                                   : nlohmann::ordered_json{{"mesh", 0}});
        g["scenes"][0]["nodes"] = {2};
    });
}
// A COLLADA file of one triangle under `depth` nested nodes.
std::string nestedColladaText(int depth) {
    std::string nodes;
    for (int i = 0; i < depth; ++i) nodes += "<node>";
    nodes += "<instance_geometry url=\"#g\"/>";
    for (int i = 0; i < depth; ++i) nodes += "</node>";
    return R"(<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" )"
           R"(version="1.4.1"><library_geometries><geometry id="g"><mesh><source id="p">)"
           R"(<float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array><technique_common>)"
           R"(<accessor source="#pa" count="3" stride="3"><param name="X" type="float"/>)"
           R"(<param name="Y" type="float"/><param name="Z" type="float"/></accessor>)"
           R"(</technique_common></source><vertices id="v"><input semantic="POSITION" )"
           R"(source="#p"/></vertices><triangles count="1"><input semantic="VERTEX" source="#v" )"
           R"(offset="0"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries>)"
           R"(<library_visual_scenes><visual_scene id="s">)" +
           nodes +
           R"(</visual_scene></library_visual_scenes><scene><instance_visual_scene url="#s"/>)"
           R"(</scene></COLLADA>)";
}
Content nestedCollada(int depth) {
    return lazily([depth] { return nestedColladaText(depth); });
}

// `n` empty objects in a note, before a scene of nothing.
Content emptyObjects(int n) {
    return lazily([n] {
        std::string text = "{\"note\": [";
        for (int i = 0; i < n; ++i) text += i ? ",{}" : "{}";
        return text + "], \"objects\": []}";
    });
}
BadInput gltf(std::string name, Content text, std::string mentions,
              const std::string& verb = "export") {
    BadInput c =
        command(std::move(name), verb + " --scene {dir}/models/q.gltf", std::move(mentions));
    c.files = {{"models/q.gltf", std::move(text)},
               {"models/q.bin", test::quadBytes()},
               {"outside/secret.bin", test::quadBytes()}};
    return c;
}
const std::string kSweep = R"({"sweep": "s", "scenes": ["planes"], "strategies": ["opaque"])";

const BadInput kContainment[] = {
    // 1. A crash: Assimp's stack; the same graph with a shorter chain was accepted.
    gltf("GltfCycleHidingAChainOf100000", cycleHidingChain(100'000),
         "100002 nodes, more than the 100000 oitref reads"),
    gltf("GltfCycleHidingAChainOf5000", cycleHidingChain(5'000), "its ancestors form a cycle"),
    // 2. Files read from anywhere.
    gltf("GltfBufferOutsideItsFolder", quadGltf("../../../../../../../../etc/passwd"),
         "buffers[0].uri: the buffer '../../../../../../../../etc/passwd' lies outside"),
    gltf("GltfBufferAbsolute", quadGltf("/etc/passwd"), "lies outside"),
    gltf("GltfBufferPercentEncodedEscape", quadGltf("%2e%2e/outside/secret.bin"), "lies outside"),
    withLink(gltf("GltfBufferLinkedOut", quadGltf("link.bin"), "lies outside"), "models/link.bin",
             "{dir}/outside/secret.bin"),
    gltf("GltfBufferWithAScheme", quadGltf("file:///etc/passwd"),
         "only relative file names and data: URIs"),
    withFile(gltf("GltfImageOutsideItsFolder", editedQuad([](auto& g) {
                      g["images"] = {{{"uri", "../outside/secret.png"}}};
                  }),
                  "images[0].uri: the image '../outside/secret.png' lies outside"),
             "outside/secret.png", "not read"),
    withFile(
        withFile(command("SceneMeshOutsideItsFolder", "render --scene {dir}/scene/s.json",
                         "objects[0].mesh.file: the mesh file '../outside/m.ply' lies outside"),
                 "scene/s.json", withMesh("../outside/m.ply")),
        "outside/m.ply", kPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
    scene("SceneMeshAbsolute", withMesh("/usr/share/assimp/models/PLY/cube.ply"), "lies outside"),
    withFile(withFile(command("SweepSceneOutsideItsFolder", "sweep {dir}/m/s.json",
                              "scene '../outside/s.json': the scene file '../outside/s.json' "
                              "lies outside"),
                      "m/s.json", R"({"sweep": "s", "scenes": ["../outside/s.json"]})"),
             "outside/s.json", withObject(R"("mesh": {"generator": "quad"})")),
    // Found by a review after the fix: a name through a component that does not resolve (a
    // missing folder, a file, a loop) before ".." and a link out was judged by its spelling,
    // and the open followed the link. Such a name now opens nothing, as the kernel would.
    withLink(
        withFile(
            withFile(command("SceneMeshThroughAMissingFolder", "render --scene {dir}/scene/s.json",
                             "the mesh file 'nowhere/../dir-out/m.ply': no such mesh file"),
                     "scene/s.json", withMesh("nowhere/../dir-out/m.ply")),
            "outside/m.ply", kPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
        "scene/dir-out", "{dir}/outside"),
    withLink(
        withFile(
            withFile(
                command(
                    "SceneMeshThroughAFile", "render --scene {dir}/scene/s.json",
                    "the mesh file 's.json/../dir-out/m.ply': no such mesh file (not a folder)"),
                "scene/s.json", withMesh("s.json/../dir-out/m.ply")),
            "outside/m.ply", kPlyHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
        "scene/dir-out", "{dir}/outside"),
    withLink(gltf("GltfBufferThroughAMissingFolder", quadGltf("nowhere/%2e%2e/dir-out/secret.bin"),
                  "no such buffer"),
             "models/dir-out", "{dir}/outside"),
    // A sweep's folder from others: a planted link would take the sweep's writes out of it.
    withLink(withFile(command("SweepFolderWithALinkedLog", "sweep {dir}/m.json --out {dir}/sw",
                              "0000-planes-o0-f0000-g0.log: a symbolic link in the sweep's folder"),
                      "m.json", kSweep + "}"),
             "sw/jobs/0000-planes-o0-f0000-g0.log", "{dir}/outside/victim"),
    withFile(
        withLink(withFile(command("SweepFolderWithALinkedJob", "sweep {dir}/m.json --out {dir}/sw",
                                  "0000-planes-o0-f0000-g0: a symbolic link in the sweep's "
                                  "folder"),
                          "m.json", kSweep + "}"),
                 "sw/jobs/0000-planes-o0-f0000-g0", "{dir}/outside"),
        "outside/victim", "kept"),
    // A folder "x:a=1.json" beside a link "x" out: the manifest's check took the folder, the
    // loader the link with parameters (found by the second review).
    withLink(
        withFile(
            withFile(
                withFile(command("SweepSceneFolderBesideALinkOut", "sweep {dir}/m/s.json",
                                 "scene 'x:a=1.json': no such scene file beside "
                                 "the manifest"),
                         "m/s.json",
                         R"({"sweep": "s", "scenes": ["x:a=1.json"], "strategies": ["opaque"]})"),
                "m/x:a=1.json/keep", "a folder"),
            "outside/s.json", withObject(R"("mesh": {"generator": "quad"})")),
        "m/x", "{dir}/outside/s.json"),
    // 3. An output over its own input, however it is named.
    withFile(command("CompositeOutIsItsInput", "composite {dir}/w.deep.exr --out {dir}/w.deep.exr",
                     "--out "
                     "{dir}/w.deep.exr is the deep image composited"),
             "w.deep.exr", "v/1\x01"),
    withLink(withFile(command("CompositeOutLinksToItsInput",
                              "composite {dir}/w.deep.exr --out {dir}/link.exr",
                              "is the deep image composited"),
                      "w.deep.exr", "v/1\x01"),
             "link.exr", "{dir}/w.deep.exr"),
    withLink(withFile(command("CompareDiffLinksToAnInput",
                              "compare {dir}/a.png {dir}/a.png --diff {dir}/d.png",
                              "--diff {dir}/d.png is one of the images compared"),
                      "a.png", "not read"),
             "d.png", "{dir}/a.png"),
    withFile(command("ValidateJsonIsTheScene",
                     "validate --scene {dir}/s.json --strategy opaque --json {dir}/s.json",
                     "--json {dir}/s.json is the input"),
             "s.json", withObject(R"("mesh": {"generator": "quad"})")),
    withFile(command("ReportOutIsItsInput", "report {dir}/r.json --out {dir}/r.json",
                     "--out {dir}/r.json is one of the results files"),
             "r.json", "{}"),
    // 4. Hangs and memory: a FIFO or a device anywhere a file is read is refused at once.
    withFifo(command("SceneIsAFifo", "render --scene {dir}/f.json", "is a FIFO (named pipe)"),
             "f.json"),
    command("SceneIsDevZero", "render --scene /dev/zero", "/dev/zero: is a device"),
    withFifo(gltf("GltfBufferIsAFifo", quadGltf("fifo.bin"), "is a FIFO (named pipe)"),
             "models/fifo.bin"),
    withFifo(command("ImageIsAFifo", "validate --scene planes --image {dir}/f.png",
                     "is a FIFO (named pipe)"),
             "f.png"),
    command("ImageIsDevZero", "validate --scene planes --image /dev/zero",
            "/dev/zero: is a device"),
    withFifo(command("ReportInputIsAFifo", "report {dir}/r.json --out {dir}/r.html",
                     "is a FIFO (named pipe)"),
             "r.json"),
    command("ReportInputIsAFolder", "report {dir} --out {dir}/r.html", "is a folder"),
    withFifo(command("SweepManifestIsAFifo", "sweep {dir}/m.json", "is a FIFO (named pipe)"),
             "m.json"),
    // 5. Parsing in linear time: a million empty objects in seconds, or refused by count.
    scene("SceneOfAMillionEmptyObjects", emptyObjects(1'000'000),
          "note: expected a string, got an array"),
    [] {
        BadInput c =
            scene("SceneBeyondTheValueBudget", emptyObjects(2'000'000), "more than 699050 values");
        c.shellPrefix = "OITREF_MEMORY_MB=64 ";
        return c;
    }(),
    gltf("GltfOfAMillionNodes", editedQuad([](auto& g) {
             g["nodes"] = nlohmann::ordered_json::array();
             for (int i = 0; i < 1'000'000; ++i)
                 g["nodes"].push_back(nlohmann::ordered_json::object());
         }),
         "1000000 nodes, more than the 100000"),
    // 6. Numbers that overflow: refused as the JSON scenes refuse them, naming file and key.
    gltf("GltfBaseColorBeyondFloat", editedQuad([](auto& g) {
             g["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1e39, 1, 1, 0.5};
         }),
         "baseColorFactor[0]: 1e+39 is outside glTF's [0, 1]"),
    gltf("GltfEmissiveBeyondFloat", editedQuad([](auto& g) {
             g["materials"][0]["emissiveFactor"] = {1e39, 0, 0};
         }),
         "emissiveFactor[0]: 1e+39 is outside"),
    gltf("GltfLightTooBright", editedQuad([](auto& g) {
             g["extensions"]["KHR_lights_punctual"]["lights"] = {
                 {{"type", "point"}, {"intensity", 1e29}}};
             g["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
             g["scenes"][0]["nodes"].push_back(1);
         }),
         "under the scene's lights its radiance could reach"),
    scene(
        "SceneLightTooBright",
        R"({"materials": {"m": {"model": "lambert", "color": [1, 1, 1]}}, )" + kQuad +
            R"(, "lights": {"point": [{"position": [0, 0, 1], "color": [1e10, 1, 1], "intensity": 1e29}]}})",
        "material 'm': under the scene's lights its radiance could reach"),
    scene("SceneNumberBeyondDouble", withObject(R"("mesh": {"generator": "quad", "size": 1e400})"),
          "objects[0].mesh.size: the number 1e400 is beyond the range of a double"),
    gltf("GltfMatrixBeyondDouble",
         R"({"asset": {"version": "2.0"}, "nodes": [{"matrix": [1e400]}]})",
         "nodes[0].matrix[0]: the number 1e400 is beyond the range of a double"),
    // 7. Scenes that could only pass.
    gltf("GltfOfPointsOnly", editedQuad([](auto& g) {
             g["meshes"][0]["primitives"][0]["mode"] = 0;
             g["meshes"][0]["primitives"][0].erase("indices");
         }),
         "nothing to draw"),
    gltf("GltfZeroScale", editedQuad([](auto& g) {
             g["nodes"][0]["scale"] = {0, 0, 0};
         }),
         "its transform is singular"),
    scene("SceneZeroMatrix",
          withObject(
              R"("matrix": [0,0,0,0, 0,0,0,0, 0,0,0,0, 0,0,0,1], "mesh": {"generator": "quad"})"),
          "its transform is singular"),
    // 8. Exponential import: a diamond of shared children 25 levels deep.
    gltf("GltfDiamondOfSharedChildren", editedQuad([](auto& g) {
             g["nodes"] = nlohmann::ordered_json::array();
             for (int l = 0; l < 25; ++l) {
                 g["nodes"].push_back({{"children", {2 * l + 1, 2 * l + 2}}});
                 g["nodes"].push_back({{"children", {2 * l + 2}}});
             }
             g["nodes"].push_back({{"mesh", 0}});
             g["scenes"][0]["nodes"] = {0};
         }),
         "nodes[2] is a child of nodes[0] already"),
    // The same graphs in a glTF that a JSON scene names as its mesh, by name or by content.
    withFile(withFile(scene("SceneMeshIsAGltfWithACycle", withMesh("m.gltf"),
                            "m.gltf: nodes[0]: its ancestors form a cycle"),
                      "m.gltf", cycleHidingChain(10)),
             "q.bin", test::quadBytes()),
    withFile(withFile(scene("SceneMeshIsAGltfUnderAnotherName", withMesh("m.dat"),
                            "m.dat: nodes[0]: its ancestors form a cycle"),
                      "m.dat", cycleHidingChain(10)),
             "q.bin", test::quadBytes()),
    // Assimp's other importers recurse through what a file nests: a COLLADA file of 100,000
    // nested nodes overflowed the stack. Only the formats oitref checks are read, by
    // extension, and no other importer is left for Assimp to fall back on.
    withFile(
        scene("SceneMeshOfAnotherFormat", withMesh("deep.dae"),
              "deep.dae: not a mesh file oitref reads from others (by its extension: .obj, .ply"),
        "deep.dae", nestedCollada(100'000)),
    withFile(scene("SceneMeshOfAnotherFormatDisguised", withMesh("deep.obj"),
                   "deep.obj: Assimp cannot import the file"),
             "deep.obj", nestedCollada(100'000)),
    gltf("GltfOfVersion1", editedQuad([](auto& g) { g["asset"]["version"] = "1.0"; }),
         "asset.version: \"1.0\": oitref reads glTF 2.0 files only"),
    // Skins and animations are left out but read by Assimp, which read past a short
    // inverseBindMatrices (found by the review after the fix).
    gltf("GltfSkinShortOfMatrices", editedQuad([](auto& g) {
             g["accessors"].push_back({{"componentType", 5126}, {"count", 1}, {"type", "MAT4"}});
             g["skins"] = {
                 {{"joints", {0, 0, 0, 0}}, {"inverseBindMatrices", g["accessors"].size() - 1}}};
         }),
         "skins[0].inverseBindMatrices: 1 matrices for 4 joints"),
    gltf("GltfAnimationShortOfValues", editedQuad([](auto& g) {
             g["accessors"].push_back({{"componentType", 5126}, {"count", 4}, {"type", "SCALAR"}});
             g["accessors"].push_back({{"componentType", 5126}, {"count", 2}, {"type", "VEC3"}});
             const std::size_t n = g["accessors"].size();
             g["animations"] = {
                 {{"samplers", {{{"input", n - 2}, {"output", n - 1}}}},
                  {"channels",
                   {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}}}}};
         }),
         "its sampler's output holds 2 values for 4 times"),
    gltf("GltfSkinWithoutMatrices", editedQuad([](auto& g) {
             g["skins"] = {{{"joints", {0}}}};
         }),
         "skins[0]: no inverseBindMatrices"),
    gltf("GltfWeightsWithoutJoints", editedQuad([](auto& g) {
             g["accessors"].push_back({{"componentType", 5126}, {"count", 4}, {"type", "VEC4"}});
             g["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_1"] = g["accessors"].size() - 1;
         }),
         "attributes.WEIGHTS_1: without its JOINTS_1"),
    gltf("GltfAttributeLongerThanItsPositions", editedQuad([](auto& g) {
             g["accessors"].push_back(
                 {{"componentType", 5121}, {"count", 4'194'304}, {"type", "VEC4"}});
             g["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = g["accessors"].size() - 1;
             g["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = 0;
         }),
         "attributes.JOINTS_0: 4194304 elements, POSITION has 4"),
    // Buffers within the budget one by one, beyond it together (each use of a file counted).
    [] {
        BadInput c =
            withFile(gltf("GltfBuffersBeyondTheBudgetTogether", editedQuad([](auto& g) {
                              for (int i = 0; i < 2; ++i)
                                  g["buffers"].push_back({{"uri", "big.bin"}, {"byteLength", 1}});
                          }),
                          "more than a third of the 1 MiB this run may use"),
                     "models/big.bin", std::string(300'000, 'x'));
        c.shellPrefix = "OITREF_MEMORY_MB=1 ";
        return c;
    }(),
    // A scene of 200,000 materials: a lookup per name and a check of every key against every
    // name read took 13 s for 80,000.
    scene("SceneOf200000Materials", lazily([] {
              std::string text = "{\"materials\": {";
              for (int i = 0; i < 200'000; ++i)
                  text += (i ? ",\"m" : "\"m") + std::to_string(i) +
                          "\": {\"model\": \"unlit\", \"color\": [1, 1, 1]}";
              return text + "}, \"objects\": []}";
          }),
          "no objects: the scene has nothing to draw"),
    // 9. Damaged GLB containers.
    withFile(command("GlbHeaderLengthBeyondTheFile", "export --scene {dir}/q.glb",
                     "the header gives a length of 4294967295 bytes"),
             "q.glb",
             test::glbContainer(test::quadGltf(std::nullopt), test::quadBytes(), 0xFFFFFFFFu)),
    withFile(command("GlbBufferBeyondItsChunk", "export --scene {dir}/q.glb",
                     "byteLength 2147483648 is more than the 60 bytes of the BIN chunk"),
             "q.glb",
             test::glbContainer(
                 [] {
                     nlohmann::ordered_json g = test::quadGltf(std::nullopt);
                     g["buffers"][0]["byteLength"] = 1u << 31;
                     return g;
                 }(),
                 test::quadBytes())),
    // "The start and the end of each chunk must be aligned to a 4-byte boundary".
    withFile(command("GlbChunkNotAligned", "export --scene {dir}/q.glb",
                     "chunk 0's length 13 is not a multiple of 4"),
             "q.glb",
             [] {
                 const auto u32 = [](std::uint32_t v) {
                     return std::string(reinterpret_cast<const char*>(&v), 4);
                 };
                 const std::string json = R"({"asset":{}})"
                                          " ";
                 return "glTF" + u32(2) + u32(std::uint32_t(12 + 8 + json.size())) +
                        u32(std::uint32_t(json.size())) + "JSON" + json;
             }()),
    // 11. The smaller ones.
    withFile(command("SweepWidthBeyondValidate", "sweep {dir}/m.json",
                     "\"width\" must be a whole number in 1..16384"),
             "m.json", kSweep + R"(, "width": 32768})"),
    withFile(command("SweepOptionsAskForHelp", "sweep {dir}/m.json",
                     "asks for help (--help or -h): not an option a job can take"),
             "m.json", kSweep + R"(, "options": [["--help"]]})"),
    withFile(command("SweepOptionsAllowPaths", "sweep {dir}/m.json", "sets --allow-path"), "m.json",
             kSweep + R"(, "options": [["--allow-path", "/"]]})"),
    withFile(command("SweepEmptyShard", "sweep {dir}/m.json --shard ''", "--shard"), "m.json",
             kSweep + "}"),
    scene("EyeFarBeyondFloat", withCamera(R"("eye": [3e38, 3e38, 3e38])"),
          "the eye and the target must differ by a finite distance"),
};

class BadInputTest : public testing::TestWithParam<BadInput> {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("oitref-bad-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

// Issue 33: textures, their files and samplers.
std::string withTexture(const std::string& texture, const std::string& mode = "") {
    return R"({"materials": {"m": {"model": "unlit", "two_sided": true, )" + mode +
           R"("base_color_texture": )" + texture + "}}, " + kQuad + "}";
}
BadInput withPrefix(BadInput c, std::string shellPrefix) {
    c.shellPrefix = std::move(shellPrefix);
    return c;
}
BadInput exported(BadInput c) {
    c.args = "export --scene {dir}/s.json";
    return c;
}
// The quad of quadGltf with a base-colour texture of `image` (an images[] entry).
std::string texturedQuad(const nlohmann::ordered_json& image) {
    nlohmann::ordered_json g = test::quadGltf("q.bin");
    test::makeTextured(g, image);
    return g.dump();
}
// The same with a PNG of one texel as its image, changed by `edit` (run later, as above).
template <class Edit> Content editedTexturedQuad(Edit edit) {
    return lazily([edit] {
        nlohmann::ordered_json g = test::quadGltf("q.bin");
        test::makeTextured(
            g, {{"uri", std::string("data:image/png;base64,") + test::kOneTexelPngBase64}});
        edit(g);
        return g.dump();
    });
}
BadInput textureFile(std::string name, std::string file, Content bytes, std::string mentions) {
    BadInput c = scene(std::move(name), withTexture("\"" + file + "\""), std::move(mentions));
    c.files.emplace_back(std::move(file), std::move(bytes));
    return c;
}
const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

const BadInput kTextures[] = {
    scene("TextureFileMissing", withTexture(R"("gone.png")"),
          "materials.m.base_color_texture: the texture file 'gone.png': no such texture file"),
    textureFile("TextureNotAnImage", "t.png", "hello", "t.png: not an image oitref reads"),
    textureFile("TexturePngTruncated", "t.png",
                kPngSignature + std::string("\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06", 18),
                "materials.m.base_color_texture: {dir}/t.png: cannot read"),
    textureFile("TextureEmptyFile", "t.png", "", "t.png"),
    scene("TextureOutsideTheSceneFolder", withTexture(R"("../secret.png")"),
          "the texture file '../secret.png' lies outside"),
    scene("TextureNeitherFileNorGenerated", withTexture(R"({"sampler": {}})"),
          "give \"file\" or \"generate\", one of them"),
    scene("TextureUnknownPattern", withTexture(R"({"generate": "marble"})"),
          "expected \"checker\", \"smoke\" or \"leaf\", got \"marble\""),
    scene("TextureGeneratedBeyondItsLimit", withTexture(R"({"generate": "smoke", "size": 4097})"),
          "base_color_texture.size"),
    withPrefix(scene("TextureGeneratedBeyondTheMemoryBudget",
                     withTexture(R"({"generate": "smoke", "size": 4096})"),
                     "base_color_texture.size: 4096x4096 texels need 85 MiB, more than half the "
                     "memory budget (64 MiB"),
               "OITREF_MEMORY_MB=64 "),
    scene(
        "SamplerWrapUnknown", withTexture(R"({"generate": "leaf", "sampler": {"wrap": "clamp"}})"),
        "sampler.wrap: expected \"repeat\", \"mirrored-repeat\", \"clamp-to-edge\", got \"clamp\""),
    scene("SamplerFilterUnknown",
          withTexture(R"({"generate": "leaf", "sampler": {"mag_filter": "cubic"}})"),
          "sampler.mag_filter: expected \"nearest\", \"linear\", got \"cubic\""),
    scene("SamplerLodBiasBeyondTheLimit",
          withTexture(R"({"generate": "leaf", "sampler": {"lod_bias": 2.5}})"),
          "sampler.lod_bias: expected a bias within +-2"),
    scene("SamplerMaxLodBelowMinLod",
          withTexture(R"({"generate": "leaf", "sampler": {"min_lod": 2, "max_lod": 1}})"),
          "sampler.max_lod: expected max_lod >= min_lod"),
    scene("SamplerMinLodNegative",
          withTexture(R"({"generate": "leaf", "sampler": {"min_lod": -1}})"),
          "sampler.min_lod: expected a level of detail >= 0"),
    scene("SamplerKeyUnknown",
          withTexture(R"({"generate": "leaf", "sampler": {"anisotropy": 16}})"), "anisotropy"),
    withFile(exported(scene("ExportRefusesALinearTexture",
                            withTexture(R"({"file": "t.png", "encoding": "linear"})"),
                            "material 'm': its base_color_texture (t.png) is not 8-bit sRGB")),
             "t.png",
             decodeDataUri(std::string("data:;base64,") + test::kOneTexelPngBase64, "row")),
    scene("AlphaModeUnknown", withTexture(R"({"generate": "leaf"})", R"("alpha_mode": "MASK", )"),
          "alpha_mode: expected \"blend\", \"mask\", \"opaque\", got \"MASK\""),
    scene("TextureCoordinateSetOutOfRange", withTexture(R"({"generate": "leaf", "tex_coord": 2})"),
          "base_color_texture.tex_coord: 2 is outside [0, 1]"),
    scene("MetallicRoughnessTextureOnAnUnlitMaterial",
          R"({"materials": {"m": {"model": "unlit", "metallic_roughness_texture": "t.png"}}, )" +
              kQuad + "}",
          "metallic_roughness_texture: the pbr model's only"),
    scene("EmissiveTextureMissing",
          R"({"materials": {"m": {"model": "unlit", "emissive_texture": "gone.png"}}, )" + kQuad +
              "}",
          "emissive_texture"),
    scene("TextureTransformNotFinite",
          withTexture(R"({"generate": "leaf", "transform": {"scale": [1e39, 1]}})"),
          "base_color_texture.transform.scale"),
    // glTF documents' textures.
    gltf("GltfTextureImageMissing", texturedQuad({{"uri", "gone.png"}}),
         "q.gltf: images[0].uri: the image 'gone.png': no such image", "reference"),
    gltf("GltfTextureImageNotAnImage",
         texturedQuad({{"uri", "data:image/png;base64," + test::base64("hello")}}),
         "q.gltf: images[0]: not an image oitref reads", "reference"),
    gltf("GltfTextureImageTruncated",
         texturedQuad(
             {{"uri",
               "data:image/png;base64," +
                   test::base64(kPngSignature +
                                std::string("\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x06", 18))}}),
         "q.gltf: images[0]: cannot read", "reference"),
    gltf("GltfTextureImageDataUriNotBase64", texturedQuad({{"uri", "data:image/png,rawbytes"}}),
         "images[0].uri: a data URI that is not base64", "reference"),
    gltf("GltfImageInABufferViewWithoutMimeType", texturedQuad({{"bufferView", 0}}),
         "images[0]: an image in a buffer view needs its mimeType", "reference"),
    gltf("GltfImageNeitherUriNorBufferView", texturedQuad(nlohmann::ordered_json::object()),
         "images[0]: expected a uri or a bufferView, one of them", "reference"),
    gltf("GltfTextureSourceOutOfRange",
         editedTexturedQuad([](auto& g) { g["textures"][0]["source"] = 7; }),
         "textures[0].source: 7 is not an index below 1", "reference"),
    gltf("GltfTextureIndexOutOfRange", editedTexturedQuad([](auto& g) {
             g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 3;
         }),
         "materials[0].pbrMetallicRoughness.baseColorTexture.index: 3 is not an index below 1",
         "reference"),
    gltf("GltfSamplerValueGltfDoesNotDefine", editedTexturedQuad([](auto& g) {
             g["samplers"] = {{{"wrapS", 10496}}};
             g["textures"][0]["sampler"] = 0;
         }),
         "samplers[0].wrapS: 10496 is not one of glTF's 33071 CLAMP_TO_EDGE", "reference"),
    gltf("GltfTextureTransformBeyondFloat", editedTexturedQuad([](auto& g) {
             g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
                 {"KHR_texture_transform", {{"offset", {1e39, 0}}}}};
         }),
         "baseColorTexture.extensions.KHR_texture_transform.offset", "reference"),
    gltf("GltfTextureCoordinateSetMissing", editedTexturedQuad([](auto& g) {
             g["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["texCoord"] = 1;
         }),
         "meshes[0].primitives[0]: its material '", "reference"),
    // A metallic-roughness texture alone reads the second set: the same refusal.
    gltf("GltfMetallicRoughnessCoordinateSetMissing", editedTexturedQuad([](auto& g) {
             auto& pbr = g["materials"][0]["pbrMetallicRoughness"];
             pbr["metallicRoughnessTexture"] = {{"index", 0}, {"texCoord", 1}};
         }),
         "has a texture that reads TEXCOORD_1, which the primitive does not have", "reference"),
    gltf("GltfTexcoordNotFinite", editedTexturedQuad([](auto& g) {
             float uvs[8] = {0, 0, 1, 0, 1, 1, 0, 1};
             uvs[5] = std::numeric_limits<float>::quiet_NaN();
             g["buffers"][1]["uri"] =
                 "data:application/octet-stream;base64," +
                 test::base64(std::string(reinterpret_cast<const char*>(uvs), sizeof uvs));
         }),
         "attributes.TEXCOORD_0[2] is not finite", "reference"),
    withPrefix(
        scene(
            "TexturesTogetherBeyondTheMemoryBudget",
            R"({"materials": {)"
            R"("m": {"model": "unlit", "base_color_texture": {"generate": "smoke", "size": 2048}},)"
            R"("n": {"model": "unlit", "base_color_texture": {"generate": "leaf", "size": 2048}}}, )" +
                kQuad + "}",
            "the scene's textures up to this one hold 42 MiB, more than half the memory "
            "budget (64 MiB"),
        "OITREF_MEMORY_MB=64 "),
    gltf("GltfTexcoordOfTheWrongType", editedTexturedQuad([](auto& g) {
             g["accessors"][2]["componentType"] = 5121;  // bytes, not normalized
             g["accessors"][2]["type"] = "VEC2";
         }),
         "attributes.TEXCOORD_0: texture coordinates must be VEC2 of FLOAT", "reference"),
};

// What the test folder holds, to compare before and after a run: each file's bytes (a link's
// target, a FIFO's kind: a FIFO is never opened), but the run's own output and captures.
std::map<std::string, std::string> contents(const fs::path& dir) {
    std::map<std::string, std::string> found;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
        const std::string name = fs::relative(e.path(), dir).string();
        // The lock beside --out stays, empty, by design (docs/reliability.md "Output").
        if (name == "out" || name.rfind("out/", 0) == 0 || name == "stdout.txt" ||
            name == "stderr.txt" || name == ".oitref-lock.out")
            continue;
        if (e.is_symlink())
            found[name] = "link to " + fs::read_symlink(e.path()).string();
        else if (e.is_fifo())
            found[name] = "fifo";
        else if (e.is_regular_file())
            found[name] = test::readText(e.path());
        else
            found[name] = "folder";
    }
    return found;
}

TEST_P(BadInputTest, ExitsWithOneLineNamingTheProblemBeforeRendering) {
    const BadInput& c = GetParam();
    const auto expand = [&](std::string text) {
        for (std::size_t at; (at = text.find("{dir}")) != std::string::npos;)
            text.replace(at, 5, dir_.string());
        return text;
    };
    for (const auto& [name, text] : c.files) {
        fs::create_directories((dir_ / name).parent_path());
        std::ofstream(dir_ / name, std::ios::binary) << text();
    }
    for (const auto& [name, target] : c.links) {
        fs::create_directories((dir_ / name).parent_path());
        fs::create_symlink(expand(target), dir_ / name);
    }
    for (const std::string& name : c.fifos) {
        fs::create_directories((dir_ / name).parent_path());
        ASSERT_EQ(::mkfifo((dir_ / name).c_str(), 0600), 0) << name;
    }
    const std::map<std::string, std::string> before = contents(dir_);
    // What the inputs aim at outside their folders: nothing there may be opened.
    std::optional<test::CanaryWatch> outside;
    if (fs::is_directory(dir_ / "outside")) outside.emplace(dir_ / "outside");
    const std::string args = expand(c.args);
    const fs::path out = dir_ / "out";
    // Quoted so that the shell passes 'presort-lf*' as it is.
    std::string quoted;
    for (std::size_t start = 0; start < args.size();) {
        const std::size_t end = std::min(args.find(' ', start), args.size());
        quoted += '\'';
        quoted += args.substr(start, end - start);
        quoted += "' ";
        start = end + 1;
    }
    if (!args.starts_with("compare") && !args.starts_with("composite") &&
        args.find("--out") == std::string::npos)
        quoted += "--out " + out.string();
    // A hang (a FIFO opened, a quadratic parse) is a failure, not a wait.
    const test::CommandResult r = test::runOitref(quoted, dir_, c.shellPrefix + "timeout 60 ");
    EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(expand(c.mentions)), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << "rendered before refusing:\n" << r.out;
    EXPECT_EQ(r.out.find("opaque "), std::string::npos) << "rendered before refusing:\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << "output written on failure";
    if (outside)
        for (const std::string& breach : outside->breaches()) ADD_FAILURE() << breach;
    outside.reset();
    EXPECT_EQ(contents(dir_), before) << "an input changed, or a file was written beside them";
}

INSTANTIATE_TEST_SUITE_P(Issue16, BadInputTest, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<BadInput>& i) { return i.param.name; });
INSTANTIATE_TEST_SUITE_P(Issue31, BadInputTest, testing::ValuesIn(kContainment),
                         [](const testing::TestParamInfo<BadInput>& i) { return i.param.name; });
INSTANTIATE_TEST_SUITE_P(Issue33, BadInputTest, testing::ValuesIn(kTextures),
                         [](const testing::TestParamInfo<BadInput>& i) { return i.param.name; });

}  // namespace
}  // namespace oitref
