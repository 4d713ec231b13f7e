// Runs the built `oitref` command through the shell for the command-line tests.
#include "oitref_command.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace oitref::test {

CommandResult runOitref(const std::string& args, const std::filesystem::path& scratch,
                        const std::string& shellPrefix) {
    const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
    const std::string cmd = shellPrefix + std::string(OITREF_BINARY) + " " + args + " >" +
                            out.string() + " 2>" + err.string() + " </dev/null";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(out), readText(err)};
}

std::string readText(const std::filesystem::path& file) {
    std::ifstream f(file, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace oitref::test
