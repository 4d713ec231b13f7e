// The rule for files other people made (scenes/input_file.h): a file named inside another lies,
// its links resolved, inside the naming file's folder or an allowed root (checked against the
// kernel's own resolution, open(2) and /proc/self/fd, on random names built to escape); nothing but
// a regular file is opened, and none beyond the memory budget; no output replaces a file read,
// whatever path names it.
#include "scenes/input_file.h"
#include "scenes/scene_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <climits>
#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

namespace oitref {
namespace {

namespace fs = std::filesystem;

// A tree built to be escaped from:
//   base/             the folder of the naming file, base/scene.json
//   base/inner/file.bin, base/link-in -> inner/file.bin, base/dir-in -> inner
//   base/link-out -> ../outside/secret.bin, base/dir-out -> ../outside,
//   base/inner/up -> ../.., base/loop-a <-> base/loop-b, base/abs-out -> ROOT/outside/secret.bin
//   outside/secret.bin, outside/back -> ../base/inner/file.bin
class InputFileTest : public testing::Test {
protected:
    void SetUp() override {
        root_ =
            fs::temp_directory_path() / ("oitref-input-" + std::to_string(std::random_device{}()));
        base_ = root_ / "base";
        fs::create_directories(base_ / "inner");
        fs::create_directories(root_ / "outside");
        write(base_ / "scene.json", "{}");
        write(base_ / "inner" / "file.bin", "inside");
        write(root_ / "outside" / "secret.bin", "secret");
        fs::create_symlink("inner/file.bin", base_ / "link-in");
        fs::create_directory_symlink("inner", base_ / "dir-in");
        fs::create_symlink("../outside/secret.bin", base_ / "link-out");
        fs::create_directory_symlink("../outside", base_ / "dir-out");
        fs::create_directory_symlink("../..", base_ / "inner" / "up");
        fs::create_symlink("loop-b", base_ / "loop-a");
        fs::create_symlink("loop-a", base_ / "loop-b");
        fs::create_symlink(root_ / "outside" / "secret.bin", base_ / "abs-out");
        fs::create_symlink("../base/inner/file.bin", root_ / "outside" / "back");
    }
    void TearDown() override {
        ::unsetenv("OITREF_MEMORY_MB");
        fs::remove_all(root_);
    }
    static void write(const fs::path& file, const std::string& text) {
        std::ofstream(file, std::ios::binary) << text;
    }
    fs::path scene() const { return base_ / "scene.json"; }

    fs::path root_, base_;
};

// The oracle is the kernel: what open(2) opens for a path, read back from /proc/self/fd, or
// nothing when the open fails. O_PATH: a FIFO does not block, a folder opens too.
std::optional<std::string> kernelOpens(const std::string& path) {
    const int fd = ::open(path.c_str(), O_PATH | O_CLOEXEC);
    if (fd < 0) return std::nullopt;
    char target[PATH_MAX];
    const ssize_t n =
        ::readlink(("/proc/self/fd/" + std::to_string(fd)).c_str(), target, sizeof target - 1);
    ::close(fd);
    if (n < 0) return std::nullopt;
    return std::string(target, std::size_t(n));
}

bool insideByHand(const std::string& file, const std::string& folder) {
    return file == folder || file.rfind(folder + "/", 0) == 0;
}

TEST_F(InputFileTest, ReferencesStayInsideTheNamingFilesFolder) {
    const fs::path inside = fs::canonical(base_ / "inner" / "file.bin");
    for (const char* name : {"inner/file.bin", "link-in", "dir-in/file.bin",
                             "./inner/../inner/file.bin", "inner/up/base/inner/file.bin"})
        EXPECT_EQ(resolveReference(scene(), name, "mesh file"), inside) << name;
    for (const std::string& name :
         {std::string("../outside/secret.bin"), std::string("link-out"),
          std::string("dir-out/secret.bin"), std::string("abs-out"),
          std::string("inner/up/outside/secret.bin"), (root_ / "outside" / "secret.bin").string(),
          std::string("/etc/passwd"), std::string("../../../../../../../../etc/passwd"),
          std::string("inner/../../outside/secret.bin"),
          // Through a folder outside and back: the walk looks at nothing outside, so that no
          // verdict tells what lies there.
          std::string("dir-out/back"), std::string("../outside/../base/inner/file.bin")}) {
        try {
            resolveReference(scene(), name, "mesh file", "s.json: objects[0].mesh.file");
            ADD_FAILURE() << name << " was allowed";
        } catch (const SceneError& e) {
            const std::string m = e.what();
            EXPECT_EQ(
                m.rfind("s.json: objects[0].mesh.file: the mesh file '" + name + "' lies outside",
                        0),
                0u)
                << m;
            EXPECT_NE(m.find("--allow-path"), std::string::npos) << m;
        }
    }
    EXPECT_THROW(resolveReference(scene(), "", "buffer"), SceneError);
    EXPECT_THROW(resolveReference(scene(), std::string("a\0b", 3), "buffer"), SceneError);
}

// A refusal reads the same whether the file outside exists or not, so that a file cannot probe
// what lies outside its folder.
TEST_F(InputFileTest, ARefusalSaysNothingOfWhatLiesOutside) {
    const auto message = [&](const std::string& name) {
        try {
            resolveReference(scene(), name, "buffer", "x");
        } catch (const SceneError& e) {
            std::string m = e.what();
            return m.replace(m.find(name), name.size(), "NAME");
        }
        return std::string("allowed");
    };
    EXPECT_EQ(message("../outside/secret.bin"), message("../outside/absent.bin"));
    EXPECT_EQ(message("/etc/passwd"), message("/etc/no-such-file-here"));
    // Out and back in: whether the folder on the way exists, is a file or a link.
    EXPECT_EQ(message("../outside/../base/inner/file.bin"),
              message("../absent/../base/inner/file.bin"));
    EXPECT_EQ(message("../outside/../base/inner/file.bin"),
              message("../outside/secret.bin/../../base/inner/file.bin"));
    EXPECT_EQ(message("../outside/../base/inner/file.bin"),
              message("../outside/back/../../base/inner/file.bin"));
}

// A name that does not resolve (a component missing, a file where a folder must be, a loop of
// links, more than 40 links) before a way out is refused: no path it leads to is handed on to be
// opened. weakly_canonical tidied "nowhere/../dir-out/x" to "dir-out/x" and the open followed the
// link out; a chain of 41 links stopped the walk at the 41st, whose open restarted the kernel's
// count and followed the chain out (reviews of issue 31 found both).
TEST_F(InputFileTest, NamesThatDoNotResolveAreRefused) {
    fs::create_symlink("link-out", base_ / "chain-41");
    for (int i = 40; i >= 1; --i)
        fs::create_symlink("chain-" + std::to_string(i + 1),
                           base_ / ("chain-" + std::to_string(i)));
    for (const std::string name :
         {"nowhere/../dir-out/secret.bin", "nowhere/../link-out",
          "scene.json/../dir-out/secret.bin", "inner/file.bin/../../link-out",
          "loop-a/../dir-out/secret.bin", "nowhere/%2e%2e/dir-out/secret.bin",
          "nowhere/../../outside/secret.bin", "chain-1", "chain-1/"}) {
        try {
            const fs::path got = resolveReference(scene(), name, "mesh file");
            ADD_FAILURE() << name << " was allowed as " << got;
        } catch (const SceneError& e) {
            const std::string m = e.what();
            EXPECT_TRUE(m.find("no such mesh file") != std::string::npos ||
                        m.find("lies outside") != std::string::npos)
                << m;
        }
    }
    // 40 links, the last out of the folder: resolved to the end, and refused as outside.
    try {
        resolveReference(scene(), "chain-3", "mesh file");
        ADD_FAILURE() << "chain-3 was allowed";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("lies outside"), std::string::npos) << e.what();
    }
}

// Every name, built at random from parts made to escape (links out and back, "..", loops,
// missing folders, files used as folders), against the kernel: the path the rule gives opens the
// file the name opens (or both fail), and that file lies inside; a name the kernel opens inside
// the folder is never refused.
// Every name, built at random from parts made to escape (links out and back, "..", loops,
// missing folders, files used as folders), against the kernel: the path the rule gives opens the
// file the name opens, and that file lies inside; a name refused as missing opens nothing; a name
// of parts that cannot leave the folder (no "..", no link out, not absolute) is never refused as
// outside. (A name that goes out and comes back is refused, though the kernel opens it inside.)
TEST_F(InputFileTest, ContainmentAgreesWithTheKernelOnRandomPaths) {
    const std::vector<std::string> parts = {
        "..",         ".",  "inner", "file.bin", "link-in", "dir-in",  "link-out", "dir-out",
        "secret.bin", "up", "base",  "outside",  "loop-a",  "nowhere", "back",     "scene.json"};
    const std::vector<std::string> leaving = {"..", "link-out", "dir-out", "up"};
    const std::string base = fs::canonical(base_).string();
    std::mt19937 rng(0x0c0a7a1);
    int inside = 0, outside = 0, missing = 0, confined = 0;
    for (int i = 0; i < 12000; ++i) {
        const bool absolute = rng() % 5 == 0;
        std::string name = absolute ? root_.string() + "/" : "";
        bool leaves = absolute;
        const int n = 1 + int(rng() % 6);
        for (int k = 0; k < n; ++k) {
            const std::string& part = parts[rng() % parts.size()];
            leaves |= std::find(leaving.begin(), leaving.end(), part) != leaving.end();
            name += (k ? "/" : "") + part;
        }
        if (rng() % 8 == 0) name += "/";
        confined += !leaves;
        const std::string joined = name[0] == '/' ? name : base + "/" + name;
        const std::optional<std::string> truth = kernelOpens(joined);
        try {
            const std::string got = resolveReference(scene(), name, "file").string();
            EXPECT_EQ(kernelOpens(got), truth) << name << " resolved to " << got;
            EXPECT_TRUE(truth && insideByHand(*truth, base)) << name << " resolved to " << got;
            ++inside;
        } catch (const SceneError& e) {
            const std::string m = e.what();
            if (m.find("lies outside") != std::string::npos) {
                EXPECT_TRUE(leaves) << name << " cannot leave the folder: " << m;
                EXPECT_FALSE(truth && insideByHand(*truth, base) && !leaves) << name;
                ++outside;
            } else {
                EXPECT_NE(m.find("no such file"), std::string::npos) << m;
                EXPECT_FALSE(truth) << name << " refused as missing, but opens " << *truth;
                ++missing;
            }
        }
    }
    std::printf("[ measured ] containment: %d names allowed, %d refused as outside, %d as "
                "missing (%d of them confined by their parts)\n",
                inside, outside, missing, confined);
    EXPECT_GT(inside, 400);
    EXPECT_GT(outside, 400);
    EXPECT_GT(missing, 400);
}

TEST_F(InputFileTest, AnAllowedRootWidensTheRule) {
    const fs::path own = root_ / "outside";
    EXPECT_THROW(resolveReference(scene(), "../outside/secret.bin", "file"), SceneError);
    allowInputRoot(own);
    EXPECT_EQ(resolveReference(scene(), "../outside/secret.bin", "file"),
              fs::canonical(own / "secret.bin"));
    EXPECT_EQ(resolveReference(scene(), "link-out", "file"), fs::canonical(own / "secret.bin"));
    EXPECT_THROW(resolveReference(scene(), "/etc/passwd", "file"), SceneError);
    EXPECT_THROW(allowInputRoot(own / "secret.bin"), SceneError) << "a file is not a root";
    EXPECT_THROW(allowInputRoot(root_ / "nowhere"), SceneError);
}

// Each is refused at once, without blocking (a FIFO without a writer would block an open for
// reading forever), and the message says what it is.
TEST_F(InputFileTest, OnlyRegularFilesAreOpened) {
    ASSERT_EQ(::mkfifo((base_ / "fifo").c_str(), 0600), 0);
    fs::create_symlink("fifo", base_ / "to-fifo");
    fs::create_symlink("gone", base_ / "dangling");
    const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    const std::string socketPath = (base_ / "socket").string();
    ASSERT_LT(socketPath.size(), sizeof address.sun_path);
    std::copy(socketPath.begin(), socketPath.end(), address.sun_path);
    ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    const std::vector<std::pair<fs::path, std::string>> cases = {
        {base_ / "inner", "is a folder; the scene file must be a regular file"},
        {base_ / "fifo", "is a FIFO (named pipe)"},
        {base_ / "to-fifo", "is a FIFO (named pipe)"},
        {base_ / "socket", "is a socket"},
        {"/dev/zero", "is a device"},
        {"/dev/null", "is a device"},
        {base_ / "dangling", "no such scene file"},
        {base_ / "absent.json", "no such scene file"},
        {base_ / "scene.json" / "below", "no such scene file"}};
    for (const auto& [file, mentions] : cases) {
        try {
            readInputFile(file, "scene file");
            ADD_FAILURE() << file << " was read";
        } catch (const SceneError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
            EXPECT_NE(std::string(e.what()).find(mentions), std::string::npos) << e.what();
        }
    }
    ::close(s);
    EXPECT_EQ(readInputFile(base_ / "link-in", "mesh file"), "inside");
}

TEST_F(InputFileTest, FilesBeyondTheMemoryBudgetAreRefusedUnread) {
    write(base_ / "big.bin", std::string(3u << 20, 'x'));
    ::setenv("OITREF_MEMORY_MB", "2", 1);
    try {
        InputFile big(base_ / "big.bin", "buffer");
        ADD_FAILURE() << "read beyond the budget";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("holds 3 MiB, more than the 2 MiB"), std::string::npos)
            << e.what();
    }
    write(base_ / "small.bin", std::string(1u << 20, 'y'));
    EXPECT_EQ(InputFile(base_ / "small.bin", "buffer").size(), 1u << 20);
    ::setenv("OITREF_MEMORY_MB", "zero", 1);
    EXPECT_THROW(InputFile(base_ / "small.bin", "buffer"), SceneError);
}

// By identity: the path as read, another spelling, a hard link and a symbolic link all name
// the input; a file put in its place after the read does not.
TEST_F(InputFileTest, AnOutputNeverReplacesAFileRead) {
    const fs::path input = base_ / "inner" / "read.exr";
    write(input, "pixels");
    fs::create_hard_link(input, base_ / "hard.exr");
    fs::create_symlink(input, base_ / "soft.exr");
    EXPECT_EQ(readInputFile(input, "image file"), "pixels");
    for (const fs::path& out :
         {input, base_ / "inner" / "." / "read.exr", base_ / "dir-in" / ".." / "inner" / "read.exr",
          base_ / "hard.exr", base_ / "soft.exr"}) {
        EXPECT_THROW(checkNotAnInput(out, "--out"), SceneError) << out;
        EXPECT_TRUE(sameFile(out, input)) << out;
    }
    EXPECT_NO_THROW(checkNotAnInput(base_ / "new.exr", "--out"));
    write(base_ / "other.exr", "x");
    EXPECT_NO_THROW(checkNotAnInput(base_ / "other.exr", "--out"));
    EXPECT_FALSE(sameFile(base_ / "other.exr", input));
    // A new file renamed over the input is not the input (its inode may even reuse the
    // number of one deleted).
    write(base_ / "fresh.exr", "new");
    fs::rename(base_ / "fresh.exr", input);
    EXPECT_NO_THROW(checkNotAnInput(input, "--out"));
}

}  // namespace
}  // namespace oitref
