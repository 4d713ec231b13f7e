// Faults injected into the `oitref` command as a user would meet them: killed (SIGKILL) or
// interrupted (SIGINT, SIGTERM) while rendering, killed just before and just after the output
// switch, a full disk (a small tmpfs, and a file size limit), two runs into one folder, a folder
// that cannot be written. After each, --out holds either the complete old set of files or the
// complete new one, and no staging folder is left but a killed run's, which the next run
// removes (docs/reliability.md).
#include <gtest/gtest.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace oitref {
namespace {

namespace fs = std::filesystem;

// The output's files: name -> a hash of the contents, so that a failure prints names, not
// images.
using Snapshot = std::map<std::string, std::size_t>;

// A slow run (a few seconds at most) and a quick one, both writing several files per strategy.
const std::vector<std::string> kSlow = {
    "render",  "--scene", "hairball:count=300", "--strategy", "all",
    "--width", "192",     "--height",           "192",        "--quiet"};
const std::vector<std::string> kQuick = {"render", "--scene", "planes:n=4", "--strategy",
                                         "all",    "--width", "32",         "--height",
                                         "32",     "--quiet"};

class Fault : public testing::Test {
protected:
    void SetUp() override {
        root_ =
            fs::temp_directory_path() / ("oitref-fault-" + std::to_string(std::random_device{}()));
        out_ = root_ / "out";
        fs::create_directories(root_);
    }
    void TearDown() override {
        if (mounted_) ::umount2(root_.c_str(), MNT_DETACH);
        fs::remove_all(root_);
    }

    // Starts oitref with `args` and --out, its output to files in root_; `setup` runs in the
    // child before exec.
    pid_t start(std::vector<std::string> args, const std::function<void()>& setup = {}) const {
        args.push_back("--out");
        args.push_back(out_.string());
        const std::string log = (root_ / ("log-" + std::to_string(++runs_))).string();
        const pid_t pid = ::fork();
        if (pid == 0) {
            if (setup) setup();
            std::freopen("/dev/null", "r", stdin);
            std::freopen((log + ".out").c_str(), "w", stdout);
            std::freopen((log + ".err").c_str(), "w", stderr);
            std::vector<char*> argv{const_cast<char*>(OITREF_BINARY)};
            for (std::string& a : args) argv.push_back(a.data());
            argv.push_back(nullptr);
            ::execv(OITREF_BINARY, argv.data());
            ::_exit(127);
        }
        lastLog_ = log;
        return pid;
    }
    // Waits for the child: its exit code, or 128 + the signal that killed it.
    static int wait(pid_t pid) {
        int status = 0;
        ::waitpid(pid, &status, 0);
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    }
    int run(const std::vector<std::string>& args, const std::function<void()>& setup = {}) const {
        return wait(start(args, setup));
    }
    std::string lastError() const {
        std::ifstream f(lastLog_ + ".err");
        std::stringstream s;
        s << f.rdbuf();
        return s.str();
    }
    // Waits until a run has written at least one file into its staging folder.
    bool waitForStaging() const {
        for (int i = 0; i < 2000; ++i) {
            for (const fs::path& s : staging())
                if (!fs::is_empty(s)) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return false;
    }
    std::vector<fs::path> staging() const {
        std::vector<fs::path> found;
        std::error_code ec;
        for (const fs::directory_entry& e : fs::directory_iterator(root_, ec))
            if (e.path().filename().string().starts_with(".oitref-staging-"))
                found.push_back(e.path());
        return found;
    }
    // The output's files and contents; the stats files' timings differ from run to run, so
    // they are compared by name only (their contents marked "json").
    Snapshot snapshot() const {
        Snapshot s;
        for (const fs::directory_entry& e : fs::directory_iterator(out_)) {
            const std::string name = e.path().filename().string();
            std::stringstream text;
            text << std::ifstream(e.path(), std::ios::binary).rdbuf();
            s[name] = e.path().extension() == ".json" ? 0 : std::hash<std::string>{}(text.str());
        }
        return s;
    }

    fs::path root_, out_;
    bool mounted_ = false;  // root_ is a tmpfs of the test's own
    mutable int runs_ = 0;
    mutable std::string lastLog_;
};

TEST_F(Fault, KilledWhileRenderingLeavesTheOldSetAndTheNextRunCleansUp) {
    ASSERT_EQ(run(kQuick), 0) << lastError();
    const Snapshot old = snapshot();
    const pid_t slow = start(kSlow);
    ASSERT_TRUE(waitForStaging()) << "the slow run never wrote a file";
    ::kill(slow, SIGKILL);
    EXPECT_EQ(wait(slow), 128 + SIGKILL);
    EXPECT_EQ(snapshot(), old) << "the killed run changed the output";
    EXPECT_EQ(staging().size(), 1u) << "a killed run leaves its staging folder";
    ASSERT_EQ(run(kQuick), 0) << lastError();
    EXPECT_TRUE(staging().empty()) << "the next run removes the abandoned staging folder";
}

TEST_F(Fault, InterruptedWhileRenderingCleansUpAndExits128PlusTheSignal) {
    ASSERT_EQ(run(kQuick), 0) << lastError();
    const Snapshot old = snapshot();
    for (const int sig : {SIGINT, SIGTERM}) {
        const pid_t slow = start(kSlow);
        ASSERT_TRUE(waitForStaging());
        ::kill(slow, sig);
        EXPECT_EQ(wait(slow), 128 + sig);
        EXPECT_NE(lastError().find("interrupted"), std::string::npos) << lastError();
        EXPECT_EQ(snapshot(), old);
        EXPECT_TRUE(staging().empty()) << "signal " << sig << " left a staging folder";
    }
}

TEST_F(Fault, KilledAroundTheSwitchLeavesOneCompleteSet) {
    ASSERT_EQ(run(kQuick), 0) << lastError();
    const Snapshot old = snapshot();
    std::vector<std::string> other = kQuick;
    other[2] = "planes:n=5";  // other images under the same names
    const auto fault = [](const char* where) {
        return [where] { ::setenv("OITREF_FAULT", where, 1); };
    };
    EXPECT_EQ(run(other, fault("commit-before-switch")), 128 + SIGKILL);
    EXPECT_EQ(snapshot(), old) << "killed before the switch: the old set";
    EXPECT_EQ(run(other, fault("commit-after-switch")), 128 + SIGKILL);
    const Snapshot after = snapshot();
    ASSERT_EQ(run(other), 0) << lastError();
    EXPECT_EQ(after, snapshot()) << "killed after the switch: the whole new set";
    EXPECT_NE(after, old);
}

TEST_F(Fault, AFullDiskLeavesTheOldSet) {
    ASSERT_EQ(run(kQuick), 0) << lastError();
    const Snapshot old = snapshot();
    // A file size limit fails writes as a full disk does (EFBIG rather than ENOSPC); at 512x512
    // every image is larger than 16 KiB.
    std::vector<std::string> big = kQuick;
    big[6] = big[8] = "512";
    const int code = run(big, [] {
        ::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{16 * 1024, 16 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    });
    EXPECT_NE(code, 0);
    EXPECT_NE(code, 128 + SIGXFSZ) << "the run must report the failed write, not die of it";
    EXPECT_NE(lastError().find("cannot write"), std::string::npos) << lastError();
    EXPECT_EQ(snapshot(), old);
    EXPECT_TRUE(staging().empty());
}

// The same on a real full disk: a 1 MiB tmpfs, which holds the old set (about 300 KB) but not
// the new one (about 4 MB). Mounting needs CAP_SYS_ADMIN (CI runs as root); without it the test is
// skipped and the file size limit above stands for the case.
TEST_F(Fault, AFullTmpfsLeavesTheOldSet) {
    if (::mount("oitref-fault", root_.c_str(), "tmpfs", 0, "size=1m") != 0)
        GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
    mounted_ = true;
    ASSERT_EQ(run(kQuick), 0) << lastError();
    const Snapshot old = snapshot();
    // Flat planes compress to almost nothing; a random soup's images do not (about 4 MB).
    const int code = run({"render", "--scene", "soup:count=500", "--strategy", "all", "--width",
                          "256", "--height", "256", "--quiet"});
    EXPECT_EQ(code, 1) << lastError();
    EXPECT_NE(lastError().find("cannot write"), std::string::npos) << lastError();
    EXPECT_NE(lastError().find("No space left on device"), std::string::npos) << lastError();
    EXPECT_EQ(snapshot(), old);
    EXPECT_TRUE(staging().empty());
}

// The first run is stopped just before its switch (OITREF_FAULT=stop:...), holding the lock
// with everything staged, however fast the machine; the second comes while it is stopped.
TEST_F(Fault, ASecondRunIntoTheSameFolderIsRefused) {
    const pid_t first =
        start(kQuick, [] { ::setenv("OITREF_FAULT", "stop:commit-before-switch", 1); });
    int status = 0;
    ASSERT_EQ(::waitpid(first, &status, WUNTRACED), first);
    ASSERT_TRUE(WIFSTOPPED(status)) << "the first run ended before its switch";
    EXPECT_EQ(run(kQuick), 2);
    EXPECT_NE(lastError().find("another oitref run is writing to"), std::string::npos)
        << lastError();
    ::kill(first, SIGCONT);
    EXPECT_EQ(wait(first), 0);
    EXPECT_TRUE(fs::exists(out_ / "presort-lf.exr"));
    EXPECT_TRUE(staging().empty());
}

TEST_F(Fault, AFolderThatCannotBeWrittenIsRefusedUpFront) {
    out_ = "/proc/oitref-cannot-be-here";  // not writable, root or not
    EXPECT_EQ(run(kQuick), 2);
    EXPECT_NE(lastError().find("--out"), std::string::npos) << lastError();
}

}  // namespace
}  // namespace oitref
