// A failed run leaves the output folder as it was; a committed one replaces its contents in one
// switch, keeping the files it does not write; a second run into the same folder is refused;
// staging folders no live run holds are removed.
#include "app/staged_output.h"

#include <gtest/gtest.h>

#include <fstream>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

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
    // The names in `p` other than the runs' lock files.
    std::vector<std::string> entries(const fs::path& p) const {
        std::vector<std::string> names;
        for (const fs::directory_entry& e : fs::directory_iterator(p))
            if (!e.path().filename().string().starts_with(".oitref-lock."))
                names.push_back(e.path().filename().string());
        return names;
    }
    static std::string read(const fs::path& file) {
        std::string text;
        std::ifstream(file) >> text;
        return text;
    }
    static ino_t inode(const fs::path& p) {
        struct stat s {};
        ::stat(p.c_str(), &s);
        return s.st_ino;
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
    EXPECT_TRUE(entries(root_).empty()) << "staging folder removed";
    EXPECT_TRUE(fs::exists(root_ / ".oitref-lock.a.b")) << "the lock stays, named after out";
}

TEST_F(StagedOutputTest, CommitSwitchesToTheNewSetAndKeepsOtherFiles) {
    const fs::path out = root_ / "out";
    fs::create_directories(out / "sub");
    std::ofstream(out / "old.txt") << "old";
    std::ofstream(out / "same.txt") << "before";
    std::ofstream(out / "sub" / "kept.txt") << "kept";
    const ino_t folderBefore = inode(out), oldFile = inode(out / "old.txt");
    {
        StagedOutput staged(out);
        EXPECT_EQ(staged.path("x").parent_path().parent_path(), fs::weakly_canonical(root_))
            << "staged beside the destination, so that the switch is one rename";
        std::ofstream(staged.path("same.txt")) << "after";
        std::ofstream(staged.path("new.txt")) << "new";
        staged.commit();
    }
    EXPECT_EQ(read(out / "same.txt"), "after");
    EXPECT_EQ(read(out / "new.txt"), "new");
    EXPECT_EQ(read(out / "old.txt"), "old");
    EXPECT_EQ(read(out / "sub" / "kept.txt"), "kept");
    EXPECT_NE(inode(out), folderBefore) << "the folder was switched as a whole";
    EXPECT_EQ(inode(out / "old.txt"), oldFile) << "files it did not write are linked, not copied";
    EXPECT_EQ(entries(root_), std::vector<std::string>{"out"}) << "the old folder is removed";
}

TEST_F(StagedOutputTest, CommitIntoANewFolderCreatesIt) {
    const fs::path out = root_ / "a" / "b";
    {
        StagedOutput staged(out);
        std::ofstream(staged.path("one.txt")) << "1";
        staged.commit();
    }
    EXPECT_EQ(read(out / "one.txt"), "1");
    EXPECT_EQ(entries(root_), std::vector<std::string>{"a"});
}

TEST_F(StagedOutputTest, AFolderInTheWayStopsTheCommitBeforeAnyChange) {
    const fs::path out = root_ / "out";
    fs::create_directories(out / "peel.exr");
    std::ofstream(out / "a.txt") << "a";
    StagedOutput staged(out);
    std::ofstream(staged.path("peel.exr")) << "x";
    std::ofstream(staged.path("a.txt")) << "b";
    EXPECT_THROW(staged.commit(), std::runtime_error);
    EXPECT_EQ(read(out / "a.txt"), "a");
}

TEST_F(StagedOutputTest, DestinationThatCannotBeAFolderIsRefusedUpFront) {
    std::ofstream(root_ / "file") << "x";
    EXPECT_THROW(StagedOutput(root_ / "file"), std::invalid_argument);
    EXPECT_THROW(StagedOutput(root_ / "file" / "sub"), std::invalid_argument);
    EXPECT_THROW(StagedOutput(""), std::invalid_argument);
    EXPECT_THROW(StagedOutput("/"), std::invalid_argument);
    EXPECT_EQ(entries(root_), std::vector<std::string>{"file"}) << "nothing created";
}

TEST_F(StagedOutputTest, TheWorkingFolderIsRefused) {
    const fs::path out = root_ / "out";
    fs::create_directories(out / "inner");
    const fs::path before = fs::current_path();
    for (const fs::path& cwd : {out, out / "inner"}) {
        fs::current_path(cwd);
        EXPECT_THROW(StagedOutput{out}, std::invalid_argument) << cwd;
    }
    fs::current_path(before);
}

TEST_F(StagedOutputTest, ASecondRunIntoTheSameFolderIsRefusedUntilTheFirstEnds) {
    const fs::path out = root_ / "out";
    {
        StagedOutput first(out);
        try {
            StagedOutput second(out);
            ADD_FAILURE() << "two runs into one folder";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("another oitref run is writing to"),
                      std::string::npos)
                << e.what();
        }
        StagedOutput elsewhere(root_ / "other");  // a sibling folder is another lock
    }
    EXPECT_NO_THROW(StagedOutput again(out));
}

TEST_F(StagedOutputTest, RemovesStagingFoldersThatNoLiveRunHolds) {
    // A run killed before it could clean up left this one: nobody holds it locked.
    const fs::path abandoned = root_ / ".oitref-staging-out-1-42";
    fs::create_directories(abandoned);
    std::ofstream(abandoned / "half.exr") << "x";
    StagedOutput live(root_ / "live");
    const fs::path liveStaging = live.path("x").parent_path();
    { StagedOutput staged(root_ / "out"); }
    EXPECT_FALSE(fs::exists(abandoned));
    EXPECT_TRUE(fs::exists(liveStaging)) << "a live run's staging folder is locked and stays";
}

}  // namespace
}  // namespace oitref
