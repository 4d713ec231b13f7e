// The inotify watch on a canary folder (canary_watch.h).
#include "canary_watch.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <sys/inotify.h>
#include <unistd.h>

namespace oitref::test {

namespace fs = std::filesystem;

namespace {

// What an inotify event's mask says was done.
const char* doneBy(std::uint32_t mask) {
    if (mask & IN_OPEN) return "opened";
    if (mask & IN_ACCESS) return "read";
    if (mask & (IN_MODIFY | IN_CLOSE_WRITE)) return "wrote";
    if (mask & IN_ATTRIB) return "changed the attributes of";
    if (mask & IN_CREATE) return "created";
    if (mask & (IN_DELETE | IN_DELETE_SELF)) return "deleted";
    return "moved";
}

}  // namespace

CanaryWatch::CanaryWatch(const fs::path& folder) : fd_(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error(std::string("inotify_init1: ") + std::strerror(errno));
    constexpr std::uint32_t kMask = IN_OPEN | IN_ACCESS | IN_MODIFY | IN_CLOSE_WRITE | IN_ATTRIB |
                                    IN_CREATE | IN_DELETE | IN_DELETE_SELF | IN_MOVED_FROM |
                                    IN_MOVED_TO | IN_MOVE_SELF;
    // The folder is listed before it is watched: the listing opens it.
    std::vector<fs::path> paths;
    for (const fs::directory_entry& e : fs::directory_iterator(folder)) paths.push_back(e.path());
    paths.push_back(folder);
    for (const fs::path& p : paths) {
        const int wd = ::inotify_add_watch(fd_, p.c_str(), kMask | IN_DONT_FOLLOW);
        if (wd < 0)
            throw std::runtime_error("inotify_add_watch " + p.string() + ": " +
                                     std::strerror(errno));
        watched_[wd] = p;
    }
}

CanaryWatch::~CanaryWatch() {
    if (fd_ >= 0) ::close(fd_);
}

std::vector<std::string> CanaryWatch::breaches() {
    std::vector<std::string> found;
    const auto add = [&](const std::string& line) {
        if (std::find(found.begin(), found.end(), line) == found.end()) found.push_back(line);
    };
    alignas(inotify_event) char buffer[16 * 1024];
    for (;;) {
        const ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;  // EAGAIN: every event queued so far is read
        for (std::size_t at = 0; at < std::size_t(n);) {
            const auto* e = reinterpret_cast<const inotify_event*>(buffer + at);
            at += sizeof(inotify_event) + e->len;
            if (e->mask & IN_Q_OVERFLOW) {
                add("did more outside its folder than the watch could count");
                continue;
            }
            // A watch ends when its file goes; its deletion was reported.
            const auto it = watched_.find(e->wd);
            if ((e->mask & IN_IGNORED) || it == watched_.end()) continue;
            const fs::path file = e->len > 0 && e->name[0] ? it->second / e->name : it->second;
            add(std::string(doneBy(e->mask)) + " " + file.string() + " outside its folder");
        }
    }
    return found;
}

}  // namespace oitref::test
