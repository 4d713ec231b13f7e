// The rule for reading files other people made (input_file.h): containment of named files, no
// read of anything but a regular file, the memory budget, and the record of what was read.
#include "input_file.h"

#include "memory_budget.h"
#include "scene_error.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace oitref {

namespace fs = std::filesystem;

namespace {

std::mutex stateMutex;

std::vector<fs::path>& roots() {
    static std::vector<fs::path> r;
    return r;
}

// Every file read so far, by identity, with its inode's change time (an inode number freed by a
// deleted input and given to a new file is not the input) and the path it was read by.
struct ReadFile {
    timespec changed;
    fs::path path;
};
std::map<std::pair<dev_t, ino_t>, ReadFile>& filesRead() {
    static std::map<std::pair<dev_t, ino_t>, ReadFile> r;
    return r;
}

bool sameTime(const timespec& a, const timespec& b) {
    return a.tv_sec == b.tv_sec && a.tv_nsec == b.tv_nsec;
}

// Whether `file` is `folder` or lies below it; both resolved.
bool inside(const fs::path& file, const fs::path& folder) {
    auto f = file.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f) {
        if (d->empty() && std::next(d) == folder.end()) break;  // a trailing separator
        if (f == file.end() || *f != *d) return false;
    }
    return true;
}

// `p` resolved as the kernel resolves it when it opens the path (path_resolution(7)): made
// absolute, then component by component, each symbolic link read and spliced in (at most 40),
// each ".." taken on the folder reached, not on the spelling. A File's path holds no link:
// opening it opens the file `p` names. (std::filesystem::weakly_canonical stops resolving at
// the first missing component and tidies the rest by its spelling: "missing/../link/x" came
// back as ".../link/x" with the link left in, and opening that followed the link out.)
//
// With `within` given (the folders a name may reach), the walk looks at nothing outside them but
// the folders on the way down to them: a step elsewhere is Outside at once, unlooked at, so that
// no verdict depends on what lies outside ("../probe/../base/m.ply" told whether `probe`
// existed).
struct Resolved {
    enum class Kind { File, Missing, Outside } kind = Kind::Missing;
    fs::path path;    // File: the resolved path; else where the walk stopped
    std::string why;  // Missing: what the kernel's open would say, where not "no such file"
};

Resolved resolvedPath(const fs::path& p, const std::vector<fs::path>& within = {}) {
    using Kind = Resolved::Kind;
    std::error_code ec;
    const fs::path absolute = fs::absolute(p, ec);
    if (ec) return {Kind::Missing, p, "not a path"};
    std::vector<fs::path> pending;  // a stack: the next component last
    for (const fs::path& c : absolute.relative_path()) pending.push_back(c);
    std::reverse(pending.begin(), pending.end());
    fs::path done = absolute.root_path();
    int links = 0;
    // Inside one of `within`, or a folder on the way down to one.
    const auto reachable = [&](const fs::path& at) {
        return within.empty() || std::any_of(within.begin(), within.end(), [&](const fs::path& w) {
                   return inside(at, w) || inside(w, at);
               });
    };
    while (!pending.empty()) {
        const fs::path c = pending.back();
        pending.pop_back();
        if (c.empty() || c == ".") continue;  // a folder is ensured below
        if (c == "..") {
            done = done.parent_path();
            continue;
        }
        const fs::path next = done / c;
        if (!reachable(next)) return {Kind::Outside, next, ""};
        struct stat st {};
        if (::lstat(next.c_str(), &st) != 0)
            return {Kind::Missing, next, errno == ENOENT ? "" : std::strerror(errno)};
        if (S_ISLNK(st.st_mode)) {
            const fs::path target = fs::read_symlink(next, ec);
            if (ec) return {Kind::Missing, next, ec.message()};
            if (++links > 40) return {Kind::Missing, next, "too many levels of symbolic links"};
            if (target.is_absolute()) done = target.root_path();
            const fs::path relative = target.relative_path();
            const std::vector<fs::path> parts(relative.begin(), relative.end());
            pending.insert(pending.end(), parts.rbegin(), parts.rend());
            continue;
        }
        // Below a file nothing resolves, not even "." or a trailing separator.
        if (!S_ISDIR(st.st_mode) && !pending.empty()) return {Kind::Missing, next, "not a folder"};
        done = next;
    }
    // Ended on a folder above the ones it may reach ("..", or a link to one).
    if (!within.empty() && std::none_of(within.begin(), within.end(),
                                        [&](const fs::path& w) { return inside(done, w); }))
        return {Kind::Outside, done, ""};
    return {Kind::File, done, ""};
}

fs::path resolved(const fs::path& p) {
    return resolvedPath(p).path;
}

// What a path that is not a regular file is, for "FILE: is a FIFO, not a scene file".
std::string kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    return "not a regular file";
}

SceneError notAFile(const std::string& name, mode_t mode, const std::string& what) {
    return SceneError(name + ": is " + kindOf(mode) + "; the " + what + " must be a regular file");
}

std::string mib(std::uint64_t bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

}  // namespace

void allowInputRoot(const fs::path& folder) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw SceneError("--allow-path " + folder.string() + ": not a folder");
    const std::lock_guard guard(stateMutex);
    roots().push_back(resolved(folder));
}

std::vector<fs::path> allowedInputRoots() {
    const std::lock_guard guard(stateMutex);
    return roots();
}

InputFile::InputFile(const fs::path& file, std::string_view what) : path_(file), what_(what) {
    const std::string name = file.string();
    // Decided from the path first, without opening it: opening a FIFO blocks until a writer
    // comes, and opening a device can have effects of its own.
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR) throw SceneError(name + ": no such " + what_);
        throw SceneError(name + ": cannot open the " + what_ + ": " + std::strerror(errno));
    }
    if (!S_ISREG(st.st_mode)) throw notAFile(name, st.st_mode, what_);
    // Non-blocking, in case the path was replaced by a FIFO since; the type is checked again on
    // what was opened.
    fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0)
        throw SceneError(name + ": cannot open the " + what_ + ": " + std::strerror(errno));
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd_);
        throw notAFile(name, st.st_mode, what_);
    }
    size_ = std::uint64_t(st.st_size);
    const std::uint64_t budget = memoryAvailable();
    if (size_ > budget) {
        ::close(fd_);
        throw SceneError(name + ": the " + what_ + " holds " + mib(size_) + ", more than the " +
                         mib(budget) + " of memory this run may use");
    }
    const std::lock_guard guard(stateMutex);
    filesRead().insert_or_assign(std::pair{st.st_dev, st.st_ino},
                                 ReadFile{st.st_ctim, resolved(file)});
}

InputFile::~InputFile() {
    if (fd_ >= 0) ::close(fd_);
}

std::string InputFile::read() const {
    std::string bytes(size_, '\0');
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::pread(fd_, bytes.data() + done, bytes.size() - done, off_t(done));
        if (n < 0 && errno == EINTR) continue;
        if (n < 0)
            throw SceneError(path_.string() + ": cannot read the " + what_ + ": " +
                             std::strerror(errno));
        if (n == 0) break;  // shortened while being read: what there is
        done += std::size_t(n);
    }
    bytes.resize(done);
    return bytes;
}

std::string readInputFile(const fs::path& file, std::string_view what) {
    return InputFile(file, what).read();
}

namespace {

[[noreturn]] void refuseOutside(std::string_view referencing, std::string_view what,
                                const std::string& shown, const fs::path& base) {
    throw SceneError(std::string(referencing) + ": the " + std::string(what) + " '" + shown +
                     "' lies outside " + base.string() +
                     ", the folder of the file that names it: oitref reads only files beside the "
                     "file naming them (--allow-path DIR allows another folder; "
                     "docs/security.md)");
}

// The file `name` (below `base`, resolved, or absolute) names: inside `base` or an allowed root,
// or refused. A name that does not resolve is refused too, as its open would fail: the path up
// to the component at fault is never handed on to be opened (the kernel's open of it could
// succeed: a chain of 41 links restarts its count of 40 at the 41st).
fs::path containedFile(const fs::path& name, const fs::path& base, std::string_view referencing,
                       std::string_view what, const std::string& shown) {
    std::vector<fs::path> within = allowedInputRoots();
    within.insert(within.begin(), base);
    const Resolved r = resolvedPath(name, within);
    if (r.kind == Resolved::Kind::Outside) refuseOutside(referencing, what, shown, base);
    if (r.kind == Resolved::Kind::Missing)
        throw SceneError(std::string(referencing) + ": the " + std::string(what) + " '" + shown +
                         "': no such " + std::string(what) +
                         (r.why.empty() ? "" : " (" + r.why + ")"));
    return r.path;
}

}  // namespace

fs::path containedPath(const fs::path& file, const fs::path& folder, std::string_view referencing,
                       std::string_view what) {
    const fs::path base = resolved(folder);
    // Walked from the resolved folder, so that a link in the folder's own spelling (the user's
    // choice) is not a step outside.
    const fs::path below = file.lexically_relative(folder);
    const bool under = !below.empty() && *below.begin() != "..";
    return containedFile(under ? base / below : file, base, referencing, what, file.string());
}

fs::path resolveReference(const fs::path& referencing, std::string_view name, std::string_view what,
                          std::string_view place) {
    const std::string where = place.empty() ? referencing.string() : std::string(place);
    if (name.empty()) throw SceneError(where + ": the " + std::string(what) + "'s name is empty");
    if (name.find('\0') != std::string_view::npos)
        throw SceneError(where + ": the " + std::string(what) + "'s name holds a NUL character");
    const fs::path folder = referencing.has_parent_path() ? referencing.parent_path() : ".";
    const fs::path given(name);
    const fs::path base = resolved(folder);
    return containedFile(given.is_absolute() ? given : base / given, base, where, what,
                         std::string(name));
}

bool sameFile(const fs::path& a, const fs::path& b) {
    struct stat sa {};
    struct stat sb {};
    return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

void checkNotAnInput(const fs::path& output, std::string_view what) {
    struct stat st {};
    if (::stat(output.c_str(), &st) != 0) return;
    const std::lock_guard guard(stateMutex);
    const auto it = filesRead().find({st.st_dev, st.st_ino});
    if (it == filesRead().end() || !sameTime(it->second.changed, st.st_ctim)) return;
    throw SceneError(std::string(what) + " " + output.string() + " is the input " +
                     it->second.path.string() +
                     " (the same file): oitref never writes over a file it reads; choose "
                     "another output");
}

}  // namespace oitref
