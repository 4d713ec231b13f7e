// The `oitref` command as a user runs it: exit codes, one-line errors, no output on failure,
// and the files a render writes.
#include "app/image_io.h"
#include "oit/registry.h"
#include "tests/support/oitref_command.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

namespace oitref {
namespace {

namespace fs = std::filesystem;

using test::CommandResult;

class Cli : public testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("oitref-cli-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    CommandResult run(const std::string& args) const { return test::runOitref(args, dir_); }
    static std::string read(const fs::path& p) { return test::readText(p); }
    static int lines(const std::string& s) { return int(std::count(s.begin(), s.end(), '\n')); }

    fs::path dir_;
};

TEST_F(Cli, HelpExitsZero) {
    EXPECT_EQ(run("--help").exitCode, 0);
    const CommandResult r = run("render --help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("--strategy"), std::string::npos);
}

TEST_F(Cli, ListShowsScenesAndStrategies) {
    const CommandResult r = run("list");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char* name : {"planes", "blend-unsorted", "opaque", "additive", "multiplicative"})
        EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

// The JSON listing is the registry: every strategy in its order with its class under the
// default options, its options and the one that sizes its memory (one of them); every option
// with its default and the strategies that read it.
TEST_F(Cli, ListJsonIsTheRegistry) {
    const CommandResult r = run("list --json");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    const std::span<const StrategyEntry> registry = strategyRegistry();
    ASSERT_EQ(doc.at("strategies").size(), registry.size());
    for (std::size_t i = 0; i < registry.size(); ++i) {
        const StrategyEntry& e = registry[i];
        const nlohmann::json& s = doc["strategies"][i];
        EXPECT_EQ(s.at("id"), e.id);
        EXPECT_EQ(s.at("class"), guaranteeName(guaranteeOf(e, StrategyOptions{}))) << e.id;
        EXPECT_EQ(s.at("ignores_alpha"), e.ignoresAlpha) << e.id;
        ASSERT_EQ(s.at("options").size(), e.options.size()) << e.id;
        for (std::size_t k = 0; k < e.options.size(); ++k)
            EXPECT_EQ(s["options"][k], e.options[k]->name) << e.id;
        if (e.sizedBy) {
            EXPECT_EQ(s.at("sized_by"), e.sizedBy->name) << e.id;
            EXPECT_NE(std::find(e.options.begin(), e.options.end(), e.sizedBy), e.options.end())
                << e.id << " is sized by an option it does not read";
        } else {
            EXPECT_TRUE(s.at("sized_by").is_null()) << e.id;
        }
    }
    const std::span<const OptionSpec* const> specs = strategyOptionSpecs();
    ASSERT_EQ(doc.at("options").size(), specs.size());
    for (std::size_t k = 0; k < specs.size(); ++k) {
        const nlohmann::json& o = doc["options"][k];
        EXPECT_EQ(o.at("name"), specs[k]->name);
        EXPECT_EQ(o.at("default"), specs[k]->defaultValue);
        EXPECT_EQ(o.at("read_by").size(), strategiesReading(*specs[k]).size());
    }
    EXPECT_FALSE(doc.at("scenes").empty());
}

TEST_F(Cli, RenderWritesImagesStatsAndSummary) {
    const fs::path out = dir_ / "out";
    const CommandResult r =
        run("render --scene planes:n=8,width=64,height=32 --strategy all --threads 2 --out " +
            out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find(fs::absolute(out).string()), std::string::npos) << "says where";
    for (const StrategyEntry& e : strategyRegistry()) {
        for (const char* ext : {".exr", ".png", ".json"})
            EXPECT_TRUE(fs::exists(out / (strategyFileStem(e.id) + ext))) << e.id << ext;
    }
    EXPECT_TRUE(fs::exists(out / "presort-lf-star.exr")) << "'*' is spelled -star in file names";
    const Image img = readExr(out / "blend-unsorted.exr");
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 32);
    EXPECT_EQ(img.transparentCount[5], 8u);
    // The written EXR holds the closed-form composite of the 8 quads (docs/scene-format.md
    // "Built-in scenes", planes).
    glm::dvec4 exact(0.0);
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 c((37 * i % 101) / 100.0, (53 * i % 101) / 100.0, (71 * i % 101) / 100.0);
        exact += (1.0 - exact.a) * glm::dvec4(c * 0.5, 0.5);
    }
    double worst = 0;
    for (const glm::vec4& c : img.color)
        for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(double(c[k]) - exact[k]));
    EXPECT_LE(worst, 1e-6);
    const auto stats = nlohmann::json::parse(read(out / "blend-unsorted.json"));
    EXPECT_EQ(stats["fragments"]["generated"].get<std::uint64_t>(), 64u * 32u * 8u);
    EXPECT_EQ(stats["threads"].get<int>(), 2);
    EXPECT_TRUE(stats["build"].contains("version"));
    const auto summary = nlohmann::json::parse(read(out / "summary.json"));
    EXPECT_EQ(summary["renders"].size(), strategyRegistry().size());
    for (const auto& e : fs::directory_iterator(out))
        EXPECT_EQ(e.path().filename().string().rfind(".", 0), std::string::npos)
            << "temporary file left: " << e.path();
}

// Determinism reaches the files: two runs a second apart write the same bytes for every image
// (OpenImageIO would stamp each EXR with the time of writing); the stats JSON holds timings.
TEST_F(Cli, ImageFilesAreByteIdenticalFromRunToRun) {
    const std::string args = "render --scene planes:n=5,width=24,height=16 --strategy all --out ";
    ASSERT_EQ(run(args + (dir_ / "a").string()).exitCode, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    ASSERT_EQ(run(args + (dir_ / "b").string() + " --threads 2").exitCode, 0);
    int images = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "a")) {
        if (e.path().extension() == ".json") continue;
        ++images;
        EXPECT_EQ(read(e.path()), read(dir_ / "b" / e.path().filename())) << e.path().filename();
    }
    EXPECT_EQ(images, 2 * int(strategyRegistry().size()));
}

TEST_F(Cli, ReferenceWritesTheGroundTruth) {
    const fs::path out = dir_ / "ref";
    const CommandResult r =
        run("reference --scene planes:n=8,width=64,height=32 --threads 2 --out " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const Image img = readExr(out / "reference.exr");
    glm::dvec4 exact(0.0);
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 c((37 * i % 101) / 100.0, (53 * i % 101) / 100.0, (71 * i % 101) / 100.0);
        exact += (1.0 - exact.a) * glm::dvec4(c * 0.5, 0.5);
    }
    for (const glm::vec4& c : img.color)
        for (int k = 0; k < 4; ++k) ASSERT_NEAR(c[k], exact[k], 1e-7);
    const auto stats = nlohmann::json::parse(read(out / "reference.json"));
    EXPECT_EQ(stats["pixels"].get<std::uint64_t>(), 64u * 32u);
    EXPECT_EQ(stats["surfaces"].get<std::uint64_t>(), 64u * 32u * 8u);
    EXPECT_EQ(stats["candidates"]["owned"].get<std::uint64_t>(), 64u * 32u * 8u);
    EXPECT_EQ(stats["candidates"]["tested"].get<std::uint64_t>(),
              stats["candidates"]["owned"].get<std::uint64_t>() +
                  stats["candidates"]["not_owned"].get<std::uint64_t>());
    EXPECT_TRUE(stats.contains("candidates_per_s"));
    EXPECT_EQ(run("reference --strategy opaque --out " + out.string()).exitCode, 2)
        << "reference takes no --strategy";
}

TEST_F(Cli, ValidatePassesOnPlanesAndWritesHeatMaps) {
    const fs::path out = dir_ / "val";
    const CommandResult r = run("validate --scene planes:n=8,width=64,height=48 --strategy all "
                                "--threads 2 --out " +
                                out.string());
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\nopaque +exact .* pass\n"))) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\npeel +exact .* pass\n"))) << r.out;
    EXPECT_NE(r.out.find("pass"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
    for (const char* f : {"reference.exr", "depth-complexity.png", "opaque.error.png",
                          "blend-unsorted.error.png", "additive.exr"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    const CommandResult bad = run("validate --scene planes --strategy nonsense");
    EXPECT_EQ(bad.exitCode, 2);
}

// The light-culling pass from the command line: render writes the light-count AOV (an EXR
// channel and a heat map) and the grid's figures; validate holds the culled exact strategies
// to the ground truth, which lights with every light.
TEST_F(Cli, LightCullingRendersItsAovAndValidates) {
    const fs::path out = dir_ / "lights";
    const std::string scene = "many-lights:lights=80,width=96,height=64";
    const CommandResult r = run("render --scene " + scene +
                                " --strategy presort-lf --light-culling analytic --light-cell 8 "
                                "--light-slices 8 --out " +
                                out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "presort-lf.lights.png"));
    const auto stats = nlohmann::json::parse(read(out / "presort-lf.json"));
    EXPECT_EQ(stats["light_grid"]["culling"], "analytic");
    EXPECT_EQ(stats["light_grid"]["slices"], 8);
    EXPECT_EQ(stats["light_grid"]["cells"], nlohmann::json::array({12, 8}));
    EXPECT_GT(stats["light_grid"]["grid_lights"].get<int>(), 0);
    EXPECT_TRUE(stats["ms"].contains("light_culling"));
    const CommandResult v = run("validate --scene " + scene +
                                " --strategy presort-lf --light-culling raster --threads 2");
    EXPECT_EQ(v.exitCode, 0) << v.out << v.err;
    EXPECT_NE(v.out.find("pass"), std::string::npos) << v.out;
    EXPECT_EQ(run("render --scene " + scene + " --light-culling sometimes").exitCode, 2);
}

TEST_F(Cli, ValidateFailsAnExactStrategyOffTheTruthAndPrintsTheReproducer) {
    // blend-unsorted is exact on planes drawn back to front, and wrong front to back: held to
    // the exact class, the first passes and the second fails with exit 3.
    const std::string scene = "planes:n=6,alpha=0.5,width=32,height=24,order=";
    const CommandResult b2f =
        run("validate --scene " + scene + "b2f --strategy blend-unsorted --exact");
    EXPECT_EQ(b2f.exitCode, 0) << b2f.out << b2f.err;
    EXPECT_TRUE(std::regex_search(b2f.out, std::regex("blend-unsorted +exact"))) << b2f.out;

    const CommandResult f2b =
        run("validate --scene " + scene + "f2b --strategy blend-unsorted --exact");
    EXPECT_EQ(f2b.exitCode, 3) << f2b.out << f2b.err;
    EXPECT_NE(f2b.out.find("FAIL"), std::string::npos) << f2b.out;
    EXPECT_NE(f2b.out.find("reproduce: oitref render --scene '" + scene +
                           "f2b' --strategy blend-unsorted --width 32 --height 24 "
                           "--debug-pixel "),
              std::string::npos)
        << f2b.out;
    // Without --exact the same run only reports the error.
    const CommandResult reported =
        run("validate --scene " + scene + "f2b --strategy blend-unsorted");
    EXPECT_EQ(reported.exitCode, 0) << reported.out;
    EXPECT_NE(reported.out.find("reported"), std::string::npos) << reported.out;
}

TEST_F(Cli, ValidateFramesReportsPoppingAndStrategyOptionsAreChecked) {
    const CommandResult r = run("validate --scene three-meshes-pan --width 64 --height 36 "
                                "--frames 3 --strategy presort-lf --threads 2");
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(std::regex_search(
        r.out, std::regex("temporal stability over 3 frames[^\n]*\n[^\n]*\npresort-lf +[0-9.e+-]+ "
                          "+[0-9.e+-]+ +[0-9.e+-]+ [0-9.e+-]+ [0-9.e+-]+\n")))
        << r.out;
    EXPECT_EQ(run("validate --scene three-meshes-pan --frames 11").exitCode, 2);
    EXPECT_EQ(run("validate --scene planes --frames 2").exitCode, 2) << "planes has one frame";
    EXPECT_EQ(run("validate --scene planes:width=32,height=32 --strategy wboit --wboit-weight eq9")
                  .exitCode,
              0);
    EXPECT_EQ(run("validate --scene planes --strategy wboit --wboit-weight e").exitCode, 2);
    EXPECT_EQ(run("validate --scene planes --strategy peel --peel-layers -1").exitCode, 2);
    // A layer limit makes peel approximate: reported, not failed.
    const CommandResult limited =
        run("validate --scene planes:width=32,height=32 --strategy peel --peel-layers 2");
    EXPECT_EQ(limited.exitCode, 0) << limited.out;
    EXPECT_TRUE(std::regex_search(limited.out, std::regex("peel +approximate .* reported")))
        << limited.out;
}

// Every option of every registered strategy, as the registry declares it, reaches the command
// line: a NaN or an unknown word exits 2 naming the option before anything renders, and the
// default value is accepted. A new strategy's options are checked here without a new line.
TEST_F(Cli, EveryRegisteredStrategyOptionIsCheckedOnTheCommandLine) {
    const std::string base = "render --scene planes:n=2,width=8,height=8 --threads 0 --out " +
                             (dir_ / "o").string() + " --strategy ";
    std::string defaults;
    for (const OptionSpec* spec : strategyOptionSpecs()) {
        const std::string flag = "--" + std::string(spec->name);
        if (spec->kind == OptionSpec::Kind::Flag) {
            defaults += " " + flag;
            continue;
        }
        defaults += " " + flag + " " + std::string(spec->defaultValue);
        const std::string reader(strategiesReading(*spec).front());
        const CommandResult bad = run(base + "'" + reader + "' " + flag + " nan");
        EXPECT_EQ(bad.exitCode, 2) << flag;
        EXPECT_NE(bad.err.find(flag), std::string::npos) << bad.err;
        // Named once: CLI11's prefix and the check's own were both printed before.
        EXPECT_EQ(bad.err.find(flag + ":", bad.err.find(flag) + 1), std::string::npos) << bad.err;
        EXPECT_FALSE(fs::exists(dir_ / "o")) << flag << ": nothing written";
    }
    const CommandResult fine = run(base + "all" + defaults);
    EXPECT_EQ(fine.exitCode, 0) << defaults << ": " << fine.err;
    const CommandResult list = run("list");
    for (const OptionSpec* spec : strategyOptionSpecs())
        EXPECT_NE(list.out.find("--" + std::string(spec->name)), std::string::npos) << list.out;
}

TEST_F(Cli, StrategyListsRunEachIdInOrder) {
    const fs::path out = dir_ / "list";
    const CommandResult r = run("render --scene planes:n=2,width=8,height=8 --strategy "
                                "wboit,opaque --out " +
                                out.string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(out / "wboit.exr"));
    EXPECT_TRUE(fs::exists(out / "opaque.exr"));
    EXPECT_LT(r.out.find("wboit "), r.out.find("opaque ")) << r.out;
    EXPECT_EQ(run("render --scene planes --strategy opaque,nope").exitCode, 2);
    EXPECT_EQ(run("render --scene planes --strategy opaque,opaque").exitCode, 2);
    EXPECT_EQ(run("validate --scene planes --strategy opaque,").exitCode, 2);
    const CommandResult v =
        run("validate --scene planes:width=16,height=16 --strategy presort-lf,kbuffer");
    EXPECT_EQ(v.exitCode, 0) << v.out;
    EXPECT_NE(v.out.find("kbuffer "), std::string::npos) << v.out;
}

TEST_F(Cli, CompareReportsFiguresAndExitsThreeWhenOver) {
    const fs::path a = dir_ / "a", b = dir_ / "b";
    ASSERT_EQ(
        run("render --scene planes:n=4,order=f2b,width=16,height=16 --strategy blend-unsorted "
            "--out " +
            a.string())
            .exitCode,
        0);
    ASSERT_EQ(run("reference --scene planes:n=4,order=f2b,width=16,height=16 --out " + b.string())
                  .exitCode,
              0);
    const CommandResult r =
        run("compare " + (a / "blend-unsorted.exr").string() + " " +
            (b / "reference.exr").string() + " --diff " + (dir_ / "d.png").string());
    EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
    EXPECT_NE(r.out.find("max abs error"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("256 pixels"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir_ / "d.png"));
    const CommandResult same =
        run("compare " + (b / "reference.exr").string() + " " + (b / "reference.exr").string());
    EXPECT_EQ(same.exitCode, 0) << same.out;
    EXPECT_EQ(run("compare " + (dir_ / "none.exr").string() + " " + (b / "reference.exr").string())
                  .exitCode,
              2);
}

// Images made elsewhere: oitref's own PNGs of an exact and an approximate strategy, validated
// as outside images at their own size; the exact one passes, the other fails until
// --failpercent allows it, and the heat maps are written.
TEST_F(Cli, ValidateImageJudgesOutsideImages) {
    const fs::path a = dir_ / "a";
    ASSERT_EQ(run("render --scene three-objects --width 48 --height 32 --strategy presort-lf,wboit "
                  "--out " +
                  a.string())
                  .exitCode,
              0);
    const std::string images =
        " --image " + (a / "presort-lf.png").string() + " --image " + (a / "wboit.png").string();
    const CommandResult r =
        run("validate --scene three-objects" + images + " --out " + (dir_ / "v").string());
    EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
    EXPECT_NE(r.out.find("scene three-objects, 48x32"), std::string::npos) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("presort-lf.png +image .* pass\n"))) << r.out;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("wboit.png +image .* FAIL\n"))) << r.out;
    EXPECT_NE(r.out.find("8-bit sRGB (from the file), straight alpha (from the file)"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("--debug-pixel"), std::string::npos) << "the reproducer";
    EXPECT_NE(r.out.find("image: 1 of 2 pass"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\nopaque "), std::string::npos) << "no strategy without --strategy";
    EXPECT_TRUE(fs::exists(dir_ / "v" / "image-wboit.png.error.png"));
    const CommandResult allowed =
        run("validate --scene three-objects" + images + " --failpercent 100");
    EXPECT_EQ(allowed.exitCode, 0) << allowed.out;
    const CommandResult wrongSize = run("validate --scene three-objects --width 40" + images);
    EXPECT_EQ(wrongSize.exitCode, 2);
    EXPECT_NE(wrongSize.err.find("is 48x32 but the scene renders 40x32"), std::string::npos)
        << wrongSize.err;
}

TEST_F(Cli, DebugPixelPrintsFragmentsAndErrors) {
    const CommandResult r =
        run("render --scene planes:n=3,width=16,height=16 --strategy blend-unsorted "
            "--debug-pixel 5,6 --out " +
            (dir_ / "dbg").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("pixel 5,6 frame 0: 3 fragments"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("exact composite"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("max error"), std::string::npos) << r.out;
    const CommandResult bad =
        run("render --scene planes:width=16,height=16 --debug-pixel 16,0 --out " +
            (dir_ / "x").string());
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--debug-pixel"), std::string::npos) << bad.err;
}

// Bad input: exit 2, one line on stderr naming the problem, nothing written.
void expectBadInput(const CommandResult& r, const std::string& mentions, const fs::path& out) {
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "output folder created on failure";
}

TEST_F(Cli, BadInputExitsTwoWithOneLineAndNoOutput) {
    const fs::path out = dir_ / "never";
    const std::string o = " --out " + out.string();
    expectBadInput(run("render --strategy nonsense" + o), "nonsense", out);
    expectBadInput(run("render --scene no-such-scene" + o), "no-such-scene", out);
    expectBadInput(run("render --scene planes --width 0" + o), "width", out);
    expectBadInput(run("render --scene planes --height 100000" + o), "height", out);
    expectBadInput(run("render --scene planes:n=banana" + o), "n", out);
    expectBadInput(run("render --scene " + (dir_ / "missing.json").string() + o), "missing.json",
                   out);
    std::ofstream(dir_ / "broken.json") << "{ \"camera\": ";
    expectBadInput(run("render --scene " + (dir_ / "broken.json").string() + o), "broken.json",
                   out);
    expectBadInput(run("render --threads -1" + o), "threads", out);
    expectBadInput(run("render --scene " + dir_.string() + o), "is a folder", out);
    expectBadInput(run("render --scene planes:n=3,n=4" + o), "given twice", out);
    expectBadInput(run("render --scene planes:width=8,height=8 --debug-pixel 1x2" + o),
                   "--debug-pixel", out);
    std::ofstream(dir_ / "plain") << "x";
    expectBadInput(
        run("render --scene planes:width=8,height=8 --out " + (dir_ / "plain" / "o").string()),
        "not a folder", dir_ / "plain" / "o");
}

TEST_F(Cli, FolderInTheWayOfAnOutputFileFailsWithoutPartialFiles) {
    // A folder named like an output file: found at commit, before any file is moved.
    const fs::path out = dir_ / "out";
    fs::create_directories(out / "opaque.json");
    const CommandResult r = run("render --scene planes:width=8,height=8 --out " + out.string());
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1)
        << "only the folder that was there";
}

TEST_F(Cli, SceneFileWithColonInItsPathTakesParameters) {
    const fs::path d = dir_ / "a:b";
    fs::create_directories(d);
    std::ofstream(d / "s.json") << R"({"parameters": {"alpha": 0.5},
        "camera": {"width": 8, "height": 8},
        "materials": {"m": {"model": "unlit", "alpha": "$alpha", "two_sided": true}},
        "objects": [{"material": "m", "mesh": {"generator": "quad", "size": 4}}]})";
    const CommandResult r =
        run("render --scene " + (d / "s.json").string() +
            ":alpha=0.25 --strategy blend-unsorted --out " + (dir_ / "o").string());
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NEAR(readExr(dir_ / "o" / "blend-unsorted.exr").color[0].a, 0.25f, 1e-7f);
}

}  // namespace
}  // namespace oitref
