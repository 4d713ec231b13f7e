// Runs the built `oitref` command as a user would, through the shell, and captures its exit
// code and output: shared by the tests of the command line.
#pragma once

#include <filesystem>
#include <string>

namespace oitref::test {

struct CommandResult {
    int exitCode;  // -1 when it did not exit normally (a signal)
    std::string out, err;
};

// Runs `oitref ARGS` with stdin from /dev/null, its output captured in files under `scratch`;
// `shellPrefix` runs first in the same shell (e.g. "ulimit -v 800000;").
CommandResult runOitref(const std::string& args, const std::filesystem::path& scratch,
                        const std::string& shellPrefix = "");

std::string readText(const std::filesystem::path& file);

}  // namespace oitref::test
