// Runs fuzz inputs in child processes and judges their outcomes as the command line would.
#include "fuzz_campaign.h"

#include "app/exit_status.h"
#include "app/validate_command.h"
#include "oit/registry.h"
#include "scenes/input_file.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define OITREF_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define OITREF_ASAN 1
#endif
#endif

namespace oitref::test {

namespace {

namespace fs = std::filesystem;

constexpr int kSeconds = 60;
constexpr const char* kMemoryMb = "256";

std::string sceneIn(const FuzzInput& input, const fs::path& work) {
    std::string scene = input.scene;
    for (std::size_t at; (at = scene.find("{dir}")) != std::string::npos;)
        scene.replace(at, 5, work.string());
    return scene;
}

void writeInput(const FuzzInput& input, const fs::path& work) {
    std::error_code ec;
    fs::remove_all(work, ec);
    fs::create_directories(work);
    // Catalogue scene files name their meshes relative to themselves.
    fs::create_directory_symlink(fs::path(OITREF_SOURCE_DIR) / "scenes" / "meshes",
                                 work / "meshes");
    for (const auto& [name, text] : input.files)
        std::ofstream(work / name, std::ios::binary) << text;
}

// In the child: validate the scene and leave with the command's exit status.
[[noreturn]] void validateInChild(const std::string& scene, const std::string& strategy,
                                  const fs::path& work) {
    ::setenv("OITREF_MEMORY_MB", kMemoryMb, 1);
    // As a user would with --allow-path: the catalogue's meshes (linked into the work folder)
    // and the Assimp samples (the engine scene's model) may be read.
    allowInputRoot(fs::path(OITREF_SOURCE_DIR) / "scenes" / "meshes");
    allowInputRoot("/usr/share/assimp/models");
#ifndef OITREF_ASAN
    // AddressSanitizer reserves terabytes of address space for its shadow memory.
    const rlimit limit{rlim_t{4} << 30, rlim_t{4} << 30};
    ::setrlimit(RLIMIT_AS, &limit);
#endif
    ::alarm(kSeconds);
    const int null = ::open("/dev/null", O_WRONLY);
    const int err = ::open((work / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    std::ostringstream out;  // the table, which nobody reads
    const int code = runReportingErrors(
        [&] {
            ValidateCommandOptions o;
            o.scene = scene;
            o.strategy = strategy;
            o.width = o.height = 16;
            o.threads = 0;
            return runValidate(o, out, out);
        },
        std::cerr);
    std::cerr.flush();
    ::_exit(code);
}

}  // namespace

std::string FuzzOutcome::describe() const {
    std::string what;
    if (signal == SIGALRM)
        what = "over the time limit (" + std::to_string(kSeconds) + " s)";
    else if (signal != 0)
        what = std::string("killed by signal ") + std::to_string(signal) + " (" +
               ::strsignal(signal) + ")";
    else
        what = "exit " + std::to_string(exitCode);
    return err.empty() ? what : what + ": " + err.substr(0, err.find('\n'));
}

FuzzOutcome runIsolated(const FuzzInput& input, const std::string& strategy, const fs::path& work) {
    writeInput(input, work);
    const std::string scene = sceneIn(input, work);
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = ::fork();
    if (pid == 0) validateInChild(scene, strategy, work);
    int status = 0;
    ::waitpid(pid, &status, 0);
    FuzzOutcome o;
    if (WIFSIGNALED(status))
        o.signal = WTERMSIG(status);
    else
        o.exitCode = WEXITSTATUS(status);
    std::ifstream err(work / "stderr.txt");
    std::stringstream text;
    text << err.rdbuf();
    o.err = text.str();
    return o;
}

FuzzReport runCampaign(const std::string& name, int count,
                       const std::function<FuzzInput(int)>& make, const fs::path& work) {
    const auto start = std::chrono::steady_clock::now();
    const auto& strategies = strategyRegistry();
    FuzzReport report;
    for (int i = 0; i < count; ++i) {
        const FuzzInput input = make(i);
        const std::string strategy(strategies[std::size_t(i) % strategies.size()].id);
        const FuzzOutcome o = runIsolated(input, strategy, work);
        ++report.inputs;
        if (o.acceptable()) {
            ++(o.exitCode == 0 ? report.validated : report.refused);
            continue;
        }
        // Keep the input where the run was started, with the command that replays it.
        const fs::path kept = fs::absolute("fuzz-findings") / (name + "-" + std::to_string(i));
        std::error_code ec;
        fs::remove_all(kept, ec);
        writeInput(input, kept);
        const std::string replay = "oitref validate --scene '" + sceneIn(input, kept) +
                                   "' --strategy '" + strategy +
                                   "' --width 16 --height 16 --threads 0";
        std::ofstream(kept / "replay.sh")
            << "OITREF_MEMORY_MB=" << kMemoryMb << " " << replay << "\n";
        report.findings.push_back(name + " input " + std::to_string(i) + ": " + o.describe() +
                                  "\n    kept in " + kept.string() + "; replay: " + replay);
    }
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
}

int fuzzIterations(int fallback) {
    const char* n = std::getenv("OITREF_FUZZ_ITERATIONS");
    if (!n) return fallback;
    const int value = std::atoi(n);
    return value > 0 ? value : fallback;
}

}  // namespace oitref::test
