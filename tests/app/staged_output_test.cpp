// A failed run leaves the output folder as it was; a committed one replaces its files.
#include "app/staged_output.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>

namespace oitref {
namespace {

namespace fs = std::filesystem;

class StagedOutputTest : public testing::Test {
protected:
    void SetUp() override {
        root_ =
            fs::temp_directory_path() / ("oitref-stage-" + std::to_string(std::random_device{}()));
        fs::create_directories(root_);
    }
    void TearDown() override { fs::remove_all(root_); }
    std::size_t entries(const fs::path& p) const {
        return std::size_t(std::distance(fs::directory_iterator(p), fs::directory_iterator()));
    }
    fs::path root_;
};

TEST_F(StagedOutputTest, UncommittedRunLeavesNothing) {
    const fs::path out = root_ / "a" / "b";
    {
        StagedOutput staged(out);
        std::ofstream(staged.path("one.txt")) << "1";
    }
    EXPECT_FALSE(fs::exists(root_ / "a")) << "no folder created for a failed run";
    EXPECT_EQ(entries(root_), 0u) << "staging folder removed";
}

TEST_F(StagedOutputTest, CommitReplacesFilesAndKeepsOthers) {
    const fs::path out = root_ / "out";
    fs::create_directories(out);
    std::ofstream(out / "old.txt") << "old";
    std::ofstream(out / "same.txt") << "before";
    {
        StagedOutput staged(out);
        std::ofstream(staged.path("same.txt")) << "after";
        std::ofstream(staged.path("new.txt")) << "new";
        staged.commit();
    }
    std::ifstream same(out / "same.txt");
    std::string text;
    same >> text;
    EXPECT_EQ(text, "after");
    EXPECT_TRUE(fs::exists(out / "old.txt"));
    EXPECT_TRUE(fs::exists(out / "new.txt"));
    EXPECT_EQ(entries(root_), 1u) << "only the output folder remains";
}

TEST_F(StagedOutputTest, DestinationThatCannotBeAFolderIsRefusedUpFront) {
    std::ofstream(root_ / "file") << "x";
    EXPECT_THROW(StagedOutput(root_ / "file"), std::invalid_argument);
    EXPECT_THROW(StagedOutput(root_ / "file" / "sub"), std::invalid_argument);
    EXPECT_THROW(StagedOutput(""), std::invalid_argument);
    EXPECT_EQ(entries(root_), 1u) << "nothing created";
}

TEST_F(StagedOutputTest, StagesInsideAnExistingDestination) {
    const fs::path out = root_ / "out";
    fs::create_directories(out);
    StagedOutput staged(out);
    EXPECT_EQ(fs::weakly_canonical(staged.path("x").parent_path().parent_path()),
              fs::weakly_canonical(out));
    EXPECT_EQ(entries(root_), 1u) << "the parent is not touched";
}

TEST_F(StagedOutputTest, RemovesFoldersOfRunsThatNoLongerExist) {
    // A run killed before it could clean up left this; no process has that id.
    const fs::path abandoned = root_ / ".oitref-staging-2147483647-42";
    fs::create_directories(abandoned);
    std::ofstream(abandoned / "half.exr") << "x";
    { StagedOutput staged(root_ / "out"); }
    EXPECT_FALSE(fs::exists(abandoned));
}

}  // namespace
}  // namespace oitref
