// The fuzz tests of the scene loader and the mesh import (docs/reliability.md "Fuzzing"):
// mutated catalogue scene files, mutated mesh files of every format the Assimp samples hold
// small enough (OFF, PLY, STL, OBJ, GLB and the samples' broken files), and mutated built-in
// scene specs, each validated with one strategy in a child process. Every input must be
// validated (exit 0) or refused with one line (exit 2); anything else fails the test and is kept
// with its replay command. The inputs come from fixed seeds, so each CI run tries the same ones
// ($OITREF_FUZZ_ITERATIONS runs a longer campaign). The inputs that once broke oitref are
// replayed from tests/fuzz/regressions/.
#include "fuzz_campaign.h"
#include "mutator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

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
    void SetUp() override {
        work_ =
            fs::temp_directory_path() / ("oitref-fuzz-" + std::to_string(std::random_device{}()));
    }
    void TearDown() override { fs::remove_all(work_); }

    void report(const std::string& name, const FuzzReport& r) {
        std::printf("[ measured ] fuzz %s: %d inputs, %d validated, %d refused, %zu findings, "
                    "%.0f s\n",
                    name.c_str(), r.inputs, r.validated, r.refused, r.findings.size(), r.seconds);
        for (const std::string& f : r.findings) ADD_FAILURE() << f;
        // A corpus that is refused whole tests only the parser's first check.
        EXPECT_GT(r.validated, r.inputs / 20) << name << ": too few inputs got past the loader";
        EXPECT_GT(r.refused, r.inputs / 20) << name << ": too few inputs were bad";
    }
    fs::path work_;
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
               work_));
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
               work_));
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
               work_));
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
        const FuzzOutcome o = runIsolated(input, "blend-unsorted", work_);
        EXPECT_EQ(o.exitCode, 2) << scene.filename() << ": " << o.describe();
        EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    }
}

}  // namespace
}  // namespace oitref::test
