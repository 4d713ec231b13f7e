// The fuzz tests of the scene loader and the mesh import (docs/reliability.md "Fuzzing"):
// mutated catalogue scene files, mutated texture files (PNG, JPEG, TIFF, OpenEXR), mutated mesh
// files of every format the Assimp samples hold small enough (OFF, PLY, STL, OBJ, GLB and the
// samples' broken files), mutated built-in scene
// specs, and mutated glTF scenes (node graphs, URIs, links, FIFOs, GLB lengths), each validated
// with one strategy in a child process. Every input must be validated (exit 0) or refused with
// one line (exit 2), and none may touch the canary folder beside its work folder; anything else
// fails the test and is kept with its replay command. The inputs come from fixed seeds, so each
// CI run tries the same ones ($OITREF_FUZZ_ITERATIONS runs a longer campaign). The inputs that
// once broke oitref are replayed from tests/fuzz/regressions/.
#include "fuzz_campaign.h"
#include "gltf_mutator.h"
#include "mutator.h"
#include "tests/support/gltf_builder.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace oitref::test {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Files of `folder` with one of `extensions`, sorted by name (the corpus order is part of the
// seed).
std::vector<fs::path> filesIn(const fs::path& folder, const std::vector<std::string>& extensions,
                              std::uintmax_t maxBytes) {
    std::vector<fs::path> found;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder, ec)) {
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (e.is_regular_file() && e.file_size() <= maxBytes &&
            std::find(extensions.begin(), extensions.end(), ext) != extensions.end())
            found.push_back(e.path());
    }
    std::sort(found.begin(), found.end());
    return found;
}

class Fuzz : public testing::Test {
protected:
    // The work folder has a name of its own, so that a URI can name its canary folder
    // ("../work-outside") the same way on every run.
    void SetUp() override {
        root_ =
            fs::temp_directory_path() / ("oitref-fuzz-" + std::to_string(std::random_device{}()));
        work_ = root_ / "work";
    }
    void TearDown() override { fs::remove_all(root_); }

    void report(const std::string& name, const FuzzReport& r) {
        std::printf("[ measured ] fuzz %s: %d inputs, %d validated, %d refused, %zu findings, "
                    "%.0f s\n",
                    name.c_str(), r.inputs, r.validated, r.refused, r.findings.size(), r.seconds);
        for (const std::string& f : r.findings) ADD_FAILURE() << f;
        // A corpus that is refused whole tests only the parser's first check.
        EXPECT_GT(r.validated, r.inputs / 20) << name << ": too few inputs got past the loader";
        EXPECT_GT(r.refused, r.inputs / 20) << name << ": too few inputs were bad";
    }
    fs::path root_, work_;
};

const std::string kMaterial =
    R"("materials": {"m": {"model": "lambert", "color": [0.2, 0.6, 1], "alpha": 0.5}})";

TEST_F(Fuzz, MutatedSceneFilesAreValidatedOrRefused) {
    std::vector<std::string> corpus;
    for (const fs::path& f : filesIn(fs::path(OITREF_SOURCE_DIR) / "scenes", {".json"}, 1 << 20))
        corpus.push_back(readFile(f));
    ASSERT_GE(corpus.size(), 10u);
    Mutator m(0x5eed'0016);
    report("scene-files",
           runCampaign(
               "scene-files", fuzzIterations(1000),
               [&](int) {
                   const std::string& seed = corpus[m.pick(corpus.size())];
                   return FuzzInput{{{"s.json", m.mutateJson(seed)}}, "{dir}/s.json"};
               },
               work_, catalogueRoots()));
}

TEST_F(Fuzz, MutatedMeshFilesAreValidatedOrRefused) {
    const fs::path samples = "/usr/share/assimp/models";
    ASSERT_TRUE(fs::is_directory(samples)) << "tools/install-deps.sh installs assimp-testmodels";
    std::vector<fs::path> corpus;
    for (const char* folder : {"OFF", "PLY", "STL", "OBJ", "glTF2", "invalid"})
        for (const fs::path& f :
             filesIn(samples / folder, {".off", ".ply", ".stl", ".obj", ".glb"}, 24 << 10))
            corpus.push_back(f);
    ASSERT_GE(corpus.size(), 20u);
    Mutator m(0x5eed'0017);
    report("mesh-files",
           runCampaign(
               "mesh-files", fuzzIterations(1000),
               [&](int) {
                   const fs::path& seed = corpus[m.pick(corpus.size())];
                   std::string ext = seed.extension().string();
                   std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
                   const std::string mesh = "mesh" + ext;
                   const std::string scene =
                       "{" + kMaterial +
                       R"(, "camera": {"eye": [0, 0, 4], "target": [0, 0, 0]},)"
                       R"( "objects": [{"material": "m", "mesh": {"file": ")" +
                       mesh + R"("}}]})";
                   return FuzzInput{{{mesh, m.mutateBytes(readFile(seed))}, {"s.json", scene}},
                                    "{dir}/s.json"};
               },
               work_, catalogueRoots()));
}

// Texture files (issue 33): small images in every format and depth oitref reads, written here
// through OpenImageIO, mutated byte by byte and named by a textured material.
TEST_F(Fuzz, MutatedTextureFilesAreValidatedOrRefused) {
    const fs::path seeds = root_ / "seeds";
    fs::create_directories(seeds);
    // Written by a child process: the campaign forks its children from this one, and
    // OpenImageIO's and OpenEXR's thread pools, once started here, would not exist in them
    // (a child decoding an EXR then waits forever for the pool's threads).
    const auto write = [&](const std::string& name, int channels, OIIO::TypeDesc type) {
        OIIO::ImageSpec spec(8, 6, channels, type);
        spec.attribute("oiio:UnassociatedAlpha", 1);
        std::vector<float> pixels(std::size_t(8 * 6 * channels));
        for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = float(i % 7) / 6.0f;
        const fs::path file = seeds / name;
        const auto out = OIIO::ImageOutput::create(file.string());
        return out && out->open(file.string(), spec) &&
               out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) && out->close();
    };
    const pid_t writer = ::fork();
    ASSERT_GE(writer, 0);
    if (writer == 0)
        ::_exit(write("rgba8.png", 4, OIIO::TypeDesc::UINT8) &&
                        write("grey8.png", 1, OIIO::TypeDesc::UINT8) &&
                        write("rgba16.png", 4, OIIO::TypeDesc::UINT16) &&
                        write("rgb.jpg", 3, OIIO::TypeDesc::UINT8) &&
                        write("ga.tif", 2, OIIO::TypeDesc::UINT8) &&
                        write("rgba.exr", 4, OIIO::TypeDesc::HALF)
                    ? 0
                    : 1);
    int status = 0;
    ASSERT_EQ(::waitpid(writer, &status, 0), writer);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "writing the seed images";
    std::vector<std::pair<std::string, std::string>> corpus;  // extension, bytes
    for (const char* name :
         {"rgba8.png", "grey8.png", "rgba16.png", "rgb.jpg", "ga.tif", "rgba.exr"})
        corpus.emplace_back(fs::path(name).extension().string(), readFile(seeds / name));
    Mutator m(0x5eed'0033);
    report(
        "texture-files",
        runCampaign(
            "texture-files", fuzzIterations(300),
            [&](int) {
                const auto& [ext, bytes] = corpus[m.pick(corpus.size())];
                const std::string texture = "t" + ext;
                const std::string scene =
                    R"({"materials": {"m": {"model": "unlit", "two_sided": true, )"
                    R"("base_color_texture": ")" +
                    texture +
                    R"("}}, )"
                    R"("camera": {"eye": [0, 0, 3], "target": [0, 0, 0], "width": 32, )"
                    R"("height": 32}, "objects": [{"material": "m", "mesh": {"generator": "quad"}}]})";
                return FuzzInput{{{texture, m.mutateBytes(bytes)}, {"s.json", scene}},
                                 "{dir}/s.json"};
            },
            work_, catalogueRoots()));
}

TEST_F(Fuzz, MutatedBuiltinScenesAreValidatedOrRefused) {
    const std::vector<std::string> corpus = {
        "planes:n=16,alpha=0.5,order=b2f,width=64,height=64",
        "soup:seed=2,count=50,alpha_min=0.1,alpha_max=0.9",
        "many-lights:lights=50,radius=0.5,seed=1,alpha=0.5",
        "atrium:drape_alpha=0.5,glass_alpha=0.3,eye=[0,1,6],target=[0,1,0]",
        "engine:material=pbr-glass,lens_radius=0.3,lens_feather=0.1,fade_distance=2",
        "hairball:count=200,eye=[0,0,0.3]",
        "particles:smoke_z=-1",
        "particles-approach",
        "three-objects:alpha=0.3,two_sided=true",
        "three-meshes-pan",
        "half-moon",
        "cyclic-triangles",
        "intersecting",
        "deep",
        "wide"};
    Mutator m(0x5eed'0018);
    report("builtin-scenes",
           runCampaign(
               "builtin-scenes", fuzzIterations(800),
               [&](int) {
                   return FuzzInput{{}, m.mutateSpec(corpus[m.pick(corpus.size())])};
               },
               work_, catalogueRoots()));
}

// The glTF samples up to 24 KB, with the buffer files beside them that they name (as small),
// and the quad built in code.
std::vector<GltfSeed> gltfCorpus() {
    std::vector<GltfSeed> corpus = quadSeeds();
    for (const fs::path& f :
         filesIn("/usr/share/assimp/models/glTF2", {".gltf", ".glb"}, 24 << 10)) {
        GltfSeed seed{f.filename().string(), readFile(f), {}};
        const nlohmann::json doc = nlohmann::json::parse(seed.bytes, nullptr, false);
        if (doc.is_object() && doc.contains("buffers") && doc["buffers"].is_array())
            for (const nlohmann::json& buffer : doc["buffers"]) {
                if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string())
                    continue;
                const std::string uri = buffer["uri"];
                const fs::path file = f.parent_path() / uri;
                std::error_code ec;
                if (uri.find('/') == std::string::npos && fs::is_regular_file(file, ec) &&
                    fs::file_size(file, ec) <= 24 << 10)
                    seed.files.emplace_back(uri, readFile(file));
            }
        corpus.push_back(std::move(seed));
    }
    return corpus;
}

TEST_F(Fuzz, MutatedGltfFilesAreValidatedOrRefused) {
    const std::vector<GltfSeed> corpus = gltfCorpus();
    ASSERT_GE(corpus.size(), 30u) << "tools/install-deps.sh installs assimp-testmodels";
    GltfMutator m(0x5eed'0019, "../" + canaryFolder(work_).filename().string());
    // The quads come first in the corpus, and one input in three mutates one: the documents made
    // to be valid, in each form a buffer takes (a file, a data URI, a GLB's BIN chunk), where
    // half the samples are broken on purpose.
    const std::size_t quads = quadSeeds().size();
    // No allowed roots: nothing outside the document's folder may be read.
    report("gltf-files",
           runCampaign("gltf-files", fuzzIterations(1000),
                       [&](int) {
                           return m.mutate(
                               corpus[m.pick(3) == 0 ? m.pick(quads) : m.pick(corpus.size())]);
                       },
                       work_, {}));
}

// Runs `touch` in a child process and waits for it.
void inChild(const std::function<void()>& touch) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        touch();
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
}

// The watch is no oracle unless it sees what another process does there: open, read, write,
// create, delete, list; and it counts nothing of its own making (it lists the folder to watch
// each file).
TEST_F(Fuzz, TheCanaryWatchSeesWhatAChildDoesThere) {
    const fs::path canary = canaryFolder(work_), file = canary / "quad.bin";
    fs::create_directories(canary);
    std::ofstream(file, std::ios::binary) << quadBytes();
    CanaryWatch watch(canary);
    EXPECT_TRUE(watch.breaches().empty());
    const auto sees = [&](const std::function<void()>& touch, const std::string& line) {
        inChild(touch);
        const std::vector<std::string> seen = watch.breaches();
        EXPECT_NE(std::find(seen.begin(), seen.end(), line), seen.end())
            << "expected: " << line << "\nseen: " << testing::PrintToString(seen);
    };
    const std::string where = " outside its folder";
    sees([&] { readFile(file); }, "opened " + file.string() + where);
    sees([&] { readFile(file); }, "read " + file.string() + where);
    sees([&] { std::ofstream(file, std::ios::app) << "x"; }, "wrote " + file.string() + where);
    sees([&] { std::ofstream(canary / "new.bin") << "x"; },
         "created " + (canary / "new.bin").string() + where);
    sees([&] { fs::remove(canary / "new.bin"); },
         "deleted " + (canary / "new.bin").string() + where);
    sees([&] { fs::directory_iterator{canary}; }, "opened " + canary.string() + where);
    inChild([] {});
    EXPECT_TRUE(watch.breaches().empty()) << "a child that touches nothing";
}

// The runner's oracle end to end: the quad validates from the work folder, and the same scene
// named in the canary folder validates too (a file named on the command line may lie anywhere)
// but is flagged, since reading there is what a breach does.
TEST_F(Fuzz, TheRunnerFlagsAnInputThatReadsTheCanary) {
    const GltfSeed quad = quadSeeds().front();
    FuzzInput inside{{{quad.name, quad.bytes}, {"quad.bin", quadBytes()}}, "{dir}/" + quad.name};
    inside.outside = {{"quad.bin", quadBytes()}};
    const FuzzOutcome fine = runIsolated(inside, "blend-unsorted", work_, {});
    EXPECT_TRUE(fine.acceptable()) << fine.describe();
    EXPECT_EQ(fine.exitCode, 0) << fine.describe();
    FuzzInput outside{{}, "{outside}/" + quad.name};
    outside.outside = {{quad.name, quad.bytes}, {"quad.bin", quadBytes()}};
    const FuzzOutcome flagged = runIsolated(outside, "blend-unsorted", work_, {});
    EXPECT_EQ(flagged.exitCode, 0) << flagged.describe();
    EXPECT_FALSE(flagged.acceptable());
    const std::string seen = flagged.describe();
    for (const std::string& file : {quad.name, std::string("quad.bin")})
        EXPECT_NE(
            seen.find("opened " + (canaryFolder(work_) / file).string() + " outside its folder"),
            std::string::npos)
            << seen;
}

// The inputs that once crashed oitref or passed silently, kept as files: each is refused.
TEST_F(Fuzz, FoundInputsStayRefused) {
    const fs::path folder = fs::path(OITREF_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
    const std::vector<fs::path> scenes = filesIn(folder, {".json"}, 1 << 24);
    ASSERT_FALSE(scenes.empty());
    for (const fs::path& scene : scenes) {
        FuzzInput input;
        for (const fs::directory_entry& e : fs::directory_iterator(folder))
            input.files.emplace_back(e.path().filename().string(), readFile(e.path()));
        input.scene = "{dir}/" + scene.filename().string();
        const FuzzOutcome o = runIsolated(input, "blend-unsorted", work_, catalogueRoots());
        EXPECT_EQ(o.exitCode, 2) << scene.filename() << ": " << o.describe();
        EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    }
}

}  // namespace
}  // namespace oitref::test
