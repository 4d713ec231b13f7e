// Runs fuzz inputs in child processes, judges their outcomes as the command line would, and
// watches the canary folder beside the work folder while they run.
#include "fuzz_campaign.h"

#include "app/exit_status.h"
#include "app/validate_command.h"
#include "oit/registry.h"
#include "scenes/input_file.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <optional>
#include <poll.h>
#include <sstream>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/sysmacros.h>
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
// As the address-space limit, for what it cannot hold: under AddressSanitizer there is none, and
// Assimp's allocations are not oitref's budget's to count.
constexpr std::uint64_t kMaxResident = std::uint64_t{4} << 30;

// `text` with {dir} and {outside} replaced by the work folder and its canary folder.
std::string placed(std::string text, const fs::path& work) {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"{dir}", work.string()},
                                     {"{outside}", canaryFolder(work).string()}})
        for (std::size_t at; (at = text.find(key)) != std::string::npos;)
            text.replace(at, key.size(), value);
    return text;
}

void writeFiles(const std::vector<std::pair<std::string, std::string>>& files,
                const fs::path& folder, const fs::path& work) {
    for (const auto& [name, text] : files)
        std::ofstream(folder / name, std::ios::binary) << placed(text, work);
}

void writeInput(const FuzzInput& input, const fs::path& work) {
    const fs::path canary = canaryFolder(work);
    std::error_code ec;
    fs::remove_all(work, ec);
    fs::remove_all(canary, ec);
    fs::create_directories(work);
    // Catalogue scene files name their meshes relative to themselves.
    fs::create_directory_symlink(fs::path(OITREF_SOURCE_DIR) / "scenes" / "meshes",
                                 work / "meshes");
    writeFiles(input.files, work, work);
    for (const auto& [name, target] : input.links)
        fs::create_symlink(placed(target, work), work / name);
    for (const std::string& name : input.fifos)
        if (::mkfifo((work / name).c_str(), 0600) != 0)
            throw std::runtime_error("mkfifo " + (work / name).string() + ": " +
                                     std::strerror(errno));
    // Without the privilege the name stays missing, which the input must survive as well.
    for (const std::string& name : input.devices)
        ::mknod((work / name).c_str(), S_IFCHR | 0600, ::makedev(1, 5));
    if (input.outside.empty()) return;
    fs::create_directories(canary);
    writeFiles(input.outside, canary, work);
}

// In the child: validate the scene and leave with the command's exit status.
[[noreturn]] void validateInChild(const std::string& scene, const std::string& strategy,
                                  const fs::path& work, const std::vector<fs::path>& roots) {
    ::setenv("OITREF_MEMORY_MB", kMemoryMb, 1);
    for (const fs::path& root : roots) allowInputRoot(root);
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

std::uint64_t residentBytes(pid_t pid) {
    std::ifstream statm("/proc/" + std::to_string(pid) + "/statm");
    std::uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * std::uint64_t(::sysconf(_SC_PAGESIZE));
}

// Waits for the child, looking at its resident memory every 50 ms and killing it beyond
// kMaxResident; its wait status. Without pidfd_open (Linux before 5.3) it only waits.
int waitWatchingMemory(pid_t pid, bool& overMemory) {
    const int pidfd = int(::syscall(SYS_pidfd_open, pid, 0));
    int status = 0;
    while (pidfd >= 0) {
        pollfd exited{pidfd, POLLIN, 0};
        if (::poll(&exited, 1, 50) != 0) break;  // it exited (or the poll failed: just wait)
        if (!overMemory && residentBytes(pid) > kMaxResident) {
            ::kill(pid, SIGKILL);
            overMemory = true;
        }
    }
    if (pidfd >= 0) ::close(pidfd);
    ::waitpid(pid, &status, 0);
    return status;
}

}  // namespace

fs::path canaryFolder(const fs::path& work) {
    return work.parent_path() / (work.filename().string() + "-outside");
}

std::vector<fs::path> catalogueRoots() {
    return {fs::path(OITREF_SOURCE_DIR) / "scenes" / "meshes", "/usr/share/assimp/models"};
}

std::string FuzzOutcome::describe() const {
    std::string what;
    if (overMemory)
        what = "over the memory limit (" + std::to_string(kMaxResident >> 30) + " GiB resident)";
    else if (signal == SIGALRM)
        what = "over the time limit (" + std::to_string(kSeconds) + " s)";
    else if (signal != 0)
        what = std::string("killed by signal ") + std::to_string(signal) + " (" +
               ::strsignal(signal) + ")";
    else
        what = "exit " + std::to_string(exitCode);
    if (!err.empty()) what += ": " + err.substr(0, err.find('\n'));
    for (auto it = breaches.rbegin(); it != breaches.rend(); ++it) what = *it + "; " + what;
    return what;
}

FuzzOutcome runIsolated(const FuzzInput& input, const std::string& strategy, const fs::path& work,
                        const std::vector<fs::path>& allowedRoots) {
    writeInput(input, work);
    const std::string scene = placed(input.scene, work);
    FuzzOutcome o;
    std::optional<CanaryWatch> canary;
    if (!input.outside.empty()) {
        // A root that holds the canary would allow every breach and blind the watch; the child
        // inherits the roots this process has allowed (other tests', in one process) too.
        std::vector<fs::path> roots = allowedInputRoots();
        roots.insert(roots.end(), allowedRoots.begin(), allowedRoots.end());
        const fs::path at = fs::weakly_canonical(canaryFolder(work));
        for (const fs::path& root : roots) {
            const fs::path r = fs::weakly_canonical(root);
            if (at == r || at.string().starts_with(r.string() + "/"))
                o.breaches.push_back("may read its canary " + at.string() +
                                     ": it lies under the allowed root " + r.string());
        }
        canary.emplace(canaryFolder(work));
    }
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = ::fork();
    if (pid == 0) validateInChild(scene, strategy, work, allowedRoots);
    const int status = waitWatchingMemory(pid, o.overMemory);
    if (canary) {
        const std::vector<std::string> seen = canary->breaches();
        o.breaches.insert(o.breaches.end(), seen.begin(), seen.end());
    }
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
                       const std::function<FuzzInput(int)>& make, const fs::path& work,
                       const std::vector<fs::path>& allowedRoots) {
    const auto start = std::chrono::steady_clock::now();
    const auto& strategies = strategyRegistry();
    FuzzReport report;
    for (int i = 0; i < count; ++i) {
        const FuzzInput input = make(i);
        const std::string strategy(strategies[std::size_t(i) % strategies.size()].id);
        const FuzzOutcome o = runIsolated(input, strategy, work, allowedRoots);
        ++report.inputs;
        if (o.acceptable()) {
            ++(o.exitCode == 0 ? report.validated : report.refused);
            continue;
        }
        // Keep the input where the run was started, with the command that replays it: the
        // work folder's copy under its own name, so that its canary lies beside it as it did.
        const fs::path keptRoot = fs::absolute("fuzz-findings") / (name + "-" + std::to_string(i));
        const fs::path kept = keptRoot / work.filename();
        std::error_code ec;
        fs::remove_all(keptRoot, ec);
        fs::create_directories(keptRoot);
        writeInput(input, kept);
        std::string replay = "oitref validate --scene '" + placed(input.scene, kept) +
                             "' --strategy '" + strategy + "' --width 16 --height 16 --threads 0";
        for (const fs::path& root : allowedRoots) replay += " --allow-path '" + root.string() + "'";
        std::ofstream(keptRoot / "replay.sh")
            << "OITREF_MEMORY_MB=" << kMemoryMb << " " << replay << "\n";
        report.findings.push_back(name + " input " + std::to_string(i) + ": " + o.describe() +
                                  "\n    kept in " + keptRoot.string() + "; replay: " + replay);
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
