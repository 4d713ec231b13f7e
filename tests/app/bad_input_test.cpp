// Bad input as the command meets it, one case per defect found from outside by fuzzing and
// hand-made inputs (deep nesting, non-finite cameras and transforms, NaN options, broken and
// lying mesh files, absurd sizes, duplicate keys, empty scenes): each gives exit 2 and one
// line naming the problem, writes nothing, and is refused before the first render. Running out
// of memory is not bad input: exit 1.
#include "tests/support/oitref_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace oitref {
namespace {

namespace fs = std::filesystem;

struct BadInput {
    std::string name;
    std::vector<std::pair<std::string, std::string>> files;  // written into the test folder
    std::string args;                                        // {dir} stands for the test folder
    std::string mentions;                                    // what the one line on stderr must say
    int exitCode = 2;
    std::string shellPrefix;  // e.g. a ulimit
};

std::ostream& operator<<(std::ostream& os, const BadInput& c) {
    return os << c.name;
}

const std::string kMaterial =
    R"("materials": {"m": {"model": "unlit", "color": [1, 0, 0], "alpha": 0.5, "two_sided": true}})";
const std::string kQuad = R"("objects": [{"material": "m", "mesh": {"generator": "quad"}}])";

std::string nested(int depth) {
    return "{\"note\":" + std::string(std::size_t(depth), '[') +
           std::string(std::size_t(depth), ']') + ",\"objects\":[]}";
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
    return {std::move(name),     {},       std::move(args),
            std::move(mentions), exitCode, std::move(shellPrefix)};
}
BadInput withFile(BadInput c, std::string file, std::string text) {
    c.files.emplace_back(std::move(file), std::move(text));
    return c;
}
BadInput scene(std::string name, std::string text, std::string mentions) {
    BadInput c = command(std::move(name), "render --scene {dir}/s.json", std::move(mentions));
    c.files = {{"s.json", std::move(text)}};
    return c;
}
BadInput meshFile(std::string name, std::string file, std::string text, std::string mentions) {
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

class BadInputTest : public testing::TestWithParam<BadInput> {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("oitref-bad-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_P(BadInputTest, ExitsWithOneLineNamingTheProblemBeforeRendering) {
    const BadInput& c = GetParam();
    for (const auto& [name, text] : c.files) std::ofstream(dir_ / name, std::ios::binary) << text;
    std::string args = c.args;
    for (std::size_t at; (at = args.find("{dir}")) != std::string::npos;)
        args.replace(at, 5, dir_.string());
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
    if (!args.starts_with("compare") && !args.starts_with("composite"))
        quoted += "--out " + out.string();
    const test::CommandResult r = test::runOitref(quoted, dir_, c.shellPrefix);
    EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.mentions), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << "rendered before refusing:\n" << r.out;
    EXPECT_EQ(r.out.find("opaque "), std::string::npos) << "rendered before refusing:\n" << r.out;
    EXPECT_FALSE(fs::exists(out)) << "output written on failure";
}

INSTANTIATE_TEST_SUITE_P(Issue16, BadInputTest, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<BadInput>& i) { return i.param.name; });

}  // namespace
}  // namespace oitref
