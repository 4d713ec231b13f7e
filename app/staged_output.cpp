// The output folder's lock, staging, atomic switch and interrupt cleanup (staged_output.h).
#include "staged_output.h"

#include "scenes/input_file.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <random>
#include <set>
#include <stdexcept>
#include <sys/file.h>
#include <thread>
#include <unistd.h>

namespace oitref {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kStagingPrefix = ".oitref-staging-";
constexpr std::string_view kLockPrefix = ".oitref-lock.";

// The staging folders of this process's live runs, for the interrupt thread; held by a commit
// while it switches, so that an interrupt never removes a folder halfway through the switch.
std::mutex liveMutex;
std::set<fs::path>& liveStaging() {
    static std::set<fs::path> paths;
    return paths;
}

// The nearest existing path on the way up from `p`.
fs::path nearestExisting(fs::path p) {
    while (!fs::exists(p) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
    return p;
}

// Removes the staging folders in `base` that no live run holds locked: those of runs killed
// before they could clean up. (A process id would not do: a run in another PID namespace, a
// container sharing the folder, has ids this process cannot see.)
void removeAbandonedStaging(const fs::path& base) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(base, ec)) {
        if (!e.path().filename().string().starts_with(kStagingPrefix) || !e.is_directory(ec))
            continue;
        const int fd = ::open(e.path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd < 0) continue;
        if (::flock(fd, LOCK_EX | LOCK_NB) == 0) fs::remove_all(e.path(), ec);
        ::close(fd);
    }
}

// Fault injection for the tests (docs/reliability.md): OITREF_FAULT=NAME makes the process kill
// itself at the point of that name, as a crash there would; OITREF_FAULT=stop:NAME stops it
// there (SIGSTOP) until it is continued, so that a test can act while the run holds its lock.
void faultPoint(const char* name) {
    const char* fault = std::getenv("OITREF_FAULT");
    if (!fault) return;
    if (std::strcmp(fault, name) == 0) ::raise(SIGKILL);
    if (std::strncmp(fault, "stop:", 5) == 0 && std::strcmp(fault + 5, name) == 0) ::raise(SIGSTOP);
}

// Puts into `to` hard links to (or, where the file system has none, copies of) everything of
// `from` that `to` does not have: the earlier runs' files that this run leaves alone.
void linkMissing(const fs::path& from, const fs::path& to) {
    for (const fs::directory_entry& e : fs::directory_iterator(from)) {
        const fs::path target = to / e.path().filename();
        if (e.is_directory() && !e.is_symlink()) {
            fs::create_directory(target);
            linkMissing(e.path(), target);
        } else if (!fs::exists(fs::symlink_status(target))) {
            std::error_code ec;
            if (e.is_symlink())
                fs::copy_symlink(e.path(), target);
            else if (fs::create_hard_link(e.path(), target, ec); ec)
                fs::copy_file(e.path(), target);
        }
    }
}

void removeStaging(const fs::path& staging) {
    // A file the run creates while the folder is being removed can keep it from going; try
    // again, and leave what remains to the next run's cleanup.
    std::error_code ec;
    for (int attempt = 0; attempt < 3 && fs::exists(staging, ec); ++attempt)
        fs::remove_all(staging, ec);
}

}  // namespace

StagedOutput::StagedOutput(fs::path destination) {
    if (destination.empty()) throw std::invalid_argument("the output folder name is empty");
    destination_ = fs::weakly_canonical(fs::absolute(destination));
    // "out/" and "out" are one folder, with one lock.
    if (!destination_.has_filename()) destination_ = destination_.parent_path();
    if (!destination_.has_parent_path() || destination_.parent_path() == destination_)
        throw std::invalid_argument(destination_.string() + " cannot be an output folder");
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (!ec) {
        const auto [end, _] =
            std::mismatch(destination_.begin(), destination_.end(), cwd.begin(), cwd.end());
        if (end == destination_.end())
            throw std::invalid_argument(destination_.string() +
                                        " is (or holds) the working folder: a run replaces its "
                                        "output folder as a whole, so give another one");
    }
    // Everything lives in the nearest existing folder on the way up: the lock, named after the
    // destination, and the staging folder, in the destination's parent when that exists so
    // that the switch is a rename within one folder.
    const fs::path base = nearestExisting(destination_);
    if (!fs::is_directory(base))
        throw std::invalid_argument(base == destination_
                                        ? base.string() + " exists and is not a folder"
                                        : base.string() + " is not a folder, so " +
                                              destination_.string() + " cannot be one");
    const fs::path home = base == destination_ ? destination_.parent_path() : base;
    std::string lockName(kLockPrefix);
    for (const fs::path& part : destination_.lexically_relative(home)) {
        if (lockName.size() > kLockPrefix.size()) lockName += '.';
        lockName += part.string();
    }
    const fs::path lock = home / lockName;
    lockFd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (lockFd_ < 0)
        throw std::invalid_argument("cannot write in " + home.string() + ": " +
                                    std::strerror(errno));
    if (::flock(lockFd_, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        ::close(lockFd_);
        // Held by another run; anything else is the file system (one without locks, say).
        if (error != EWOULDBLOCK)
            throw std::invalid_argument("cannot lock " + lock.string() + ": " +
                                        std::strerror(error));
        throw std::invalid_argument("another oitref run is writing to " + destination_.string() +
                                    " (it holds " + lock.string() +
                                    "); wait for it to end or choose another --out");
    }
    removeAbandonedStaging(home);
    std::random_device rd;
    do {
        staging_ = home / (std::string(kStagingPrefix) + destination_.filename().string() + "-" +
                           std::to_string(::getpid()) + "-" + std::to_string(rd()));
    } while (!fs::create_directory(staging_));
    stagingFd_ = ::open(staging_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (stagingFd_ < 0 || ::flock(stagingFd_, LOCK_EX) != 0)
        throw std::runtime_error("cannot lock " + staging_.string() + ": " + std::strerror(errno));
    const std::lock_guard guard(liveMutex);
    liveStaging().insert(staging_);
}

StagedOutput::~StagedOutput() {
    {
        const std::lock_guard guard(liveMutex);
        liveStaging().erase(staging_);
    }
    removeStaging(staging_);
    if (stagingFd_ >= 0) ::close(stagingFd_);
    if (lockFd_ >= 0) ::close(lockFd_);
}

void StagedOutput::commit() {
    const std::lock_guard guard(liveMutex);
    if (!fs::exists(destination_)) {
        fs::create_directories(destination_.parent_path());
        faultPoint("commit-before-switch");
        fs::rename(staging_, destination_);
        faultPoint("commit-after-switch");
        return;
    }
    // Check every name first, so that a folder in the way, or an input of the run that a file
    // would replace, stops the commit before any change.
    for (const fs::directory_entry& e : fs::directory_iterator(staging_))
        if (fs::is_directory(destination_ / e.path().filename()))
            throw std::runtime_error((destination_ / e.path().filename()).string() +
                                     " is a folder; cannot replace it with a file");
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(staging_))
        if (!e.is_directory())
            checkNotAnInput(destination_ / fs::relative(e.path(), staging_), "the output");
    linkMissing(destination_, staging_);
    fs::permissions(staging_, fs::status(destination_).permissions());
    faultPoint("commit-before-switch");
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, destination_.c_str(), RENAME_EXCHANGE) ==
        0) {
        faultPoint("commit-after-switch");
        removeStaging(staging_);  // now the earlier contents
        return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP)
        throw fs::filesystem_error("cannot switch", staging_, destination_,
                                   std::error_code(errno, std::generic_category()));
    // A file system without RENAME_EXCHANGE: file by file, each atomic, not the set
    // (docs/reliability.md). Renaming a link onto its own file does nothing.
    for (const fs::directory_entry& e : fs::directory_iterator(staging_))
        if (!e.is_directory()) fs::rename(e.path(), destination_ / e.path().filename());
}

void installInterruptCleanup() {
    sigset_t signals;
    sigemptyset(&signals);
    for (const int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&signals, s);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);
    std::thread([signals] {
        int sig = 0;
        if (sigwait(&signals, &sig) != 0) return;
        {
            const std::lock_guard guard(liveMutex);
            for (const fs::path& p : liveStaging()) removeStaging(p);
        }
        std::fprintf(stderr, "\noitref: interrupted (%s): the output folder is as it was\n",
                     sig == SIGINT    ? "SIGINT"
                     : sig == SIGTERM ? "SIGTERM"
                                      : "SIGHUP");
        std::_Exit(128 + sig);
    }).detach();
}

}  // namespace oitref
