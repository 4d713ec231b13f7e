// The worked example of docs/interop.md runs as written: the shell block between its
// "example: begin" and "example: end" markers, with the built oitref first on PATH, in a fresh
// folder, must exit 0 and leave the report it promises.
#include "tests/support/oitref_command.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sys/wait.h>

namespace oitref {
namespace {

namespace fs = std::filesystem;

TEST(InteropExample, RunsAsWritten) {
    const std::string doc = test::readText(fs::path(OITREF_SOURCE_DIR) / "docs/interop.md");
    const std::string begin = "<!-- example: begin -->", end = "<!-- example: end -->";
    const std::size_t b = doc.find(begin), e = doc.find(end);
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(e, std::string::npos);
    std::string block = doc.substr(b + begin.size(), e - b - begin.size());
    const std::size_t open = block.find("```sh\n"), close = block.rfind("```");
    ASSERT_NE(open, std::string::npos);
    ASSERT_NE(close, std::string::npos);
    block = block.substr(open + 6, close - open - 6);
    const fs::path dir =
        fs::temp_directory_path() / ("oitref-interop-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir);
    std::ofstream(dir / "example.sh") << "set -euo pipefail\n" << block;
    const std::string bin = fs::path(OITREF_BINARY).parent_path().string();
    const std::string cmd = "cd " + dir.string() + " && PATH=" + bin +
                            ":$PATH bash example.sh >out.txt 2>err.txt </dev/null";
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << "the example failed:\n"
        << block << "\n--- stdout\n"
        << test::readText(dir / "out.txt") << "--- stderr\n"
        << test::readText(dir / "err.txt");
    const std::string out = test::readText(dir / "out.txt");
    EXPECT_NE(out.find("image: 1 of 1 pass"), std::string::npos) << out;
    EXPECT_TRUE(fs::exists(dir / "frame/scene.gltf"));
    EXPECT_TRUE(fs::exists(dir / "frame/frame.json"));
    EXPECT_TRUE(fs::exists(dir / "report/image-readback.png.error.png"));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace oitref
