#include "staged_output.h"

#include <cerrno>
#include <csignal>
#include <random>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace oitref {

namespace fs = std::filesystem;

namespace {

// The nearest existing path on the way up from `p`.
fs::path nearestExisting(fs::path p) {
    while (!fs::exists(p) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
    return p;
}

// Moves a file; across file systems (a link to tmpfs, say) by copy and remove.
void moveFile(const fs::path& from, const fs::path& to) {
    std::error_code ec;
    fs::rename(from, to, ec);
    if (!ec) return;
    if (ec != std::errc::cross_device_link) throw fs::filesystem_error("cannot move", from, to, ec);
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
    fs::remove(from);
}

constexpr std::string_view kPrefix = ".oitref-staging-";

// Removes staging folders in `base` left by runs that were killed (Ctrl-C) before they could
// clean up: their names carry the process id, and that process no longer exists.
void removeAbandonedStaging(const fs::path& base) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(base, ec)) {
        const std::string name = e.path().filename().string();
        if (!name.starts_with(kPrefix) || !e.is_directory()) continue;
        const long pid = std::strtol(name.c_str() + kPrefix.size(), nullptr, 10);
        if (pid > 0 && ::kill(pid_t(pid), 0) == -1 && errno == ESRCH) fs::remove_all(e.path(), ec);
    }
}

}  // namespace

StagedOutput::StagedOutput(fs::path destination) {
    if (destination.empty()) throw std::invalid_argument("the output folder name is empty");
    destination_ = fs::weakly_canonical(fs::absolute(destination));
    // Stage inside the destination when it exists (same file system, and the one folder the
    // user asked us to write to), else in its nearest existing ancestor, which then gets
    // nothing but the destination itself.
    const fs::path base = nearestExisting(destination_);
    if (!fs::is_directory(base))
        throw std::invalid_argument(base == destination_
                                        ? base.string() + " exists and is not a folder"
                                        : base.string() + " is not a folder, so " +
                                              destination_.string() + " cannot be one");
    removeAbandonedStaging(base);
    std::random_device rd;
    do {
        staging_ =
            base / (std::string(kPrefix) + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    } while (!fs::create_directory(staging_));
}

StagedOutput::~StagedOutput() {
    std::error_code ec;
    fs::remove_all(staging_, ec);
}

void StagedOutput::commit() {
    fs::create_directories(destination_);
    // Check every name first, so that a folder in the way stops the commit before any move.
    for (const fs::directory_entry& e : fs::directory_iterator(staging_))
        if (fs::is_directory(destination_ / e.path().filename()))
            throw std::runtime_error((destination_ / e.path().filename()).string() +
                                     " is a folder; cannot replace it with a file");
    for (const fs::directory_entry& e : fs::directory_iterator(staging_))
        moveFile(e.path(), destination_ / e.path().filename());
}

}  // namespace oitref
