// Finds the memory a run may use from the machine, the process limits, the cgroup and the
// environment.
#include "memory_budget.h"

#include "scene.h"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

namespace oitref {

namespace {

// A cgroup memory limit file holds a number of bytes, or "max" (v2) or a huge number (v1)
// for none; both read as no limit.
std::uint64_t limitInFile(const std::string& file) {
    std::ifstream in(file);
    std::string text;
    if (!(in >> text)) return UINT64_MAX;
    std::uint64_t bytes = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), bytes);
    return ec == std::errc() && end == text.data() + text.size() ? bytes : UINT64_MAX;
}

// The memory cgroup's limit, v2 or v1, at the process's own cgroup and at the root of the
// hierarchy (what a container with its own cgroup namespace sees).
std::uint64_t cgroupLimit() {
    std::uint64_t bytes = limitInFile("/sys/fs/cgroup/memory.max");
    bytes = std::min(bytes, limitInFile("/sys/fs/cgroup/memory/memory.limit_in_bytes"));
    std::ifstream groups("/proc/self/cgroup");
    for (std::string line; std::getline(groups, line);) {
        const std::size_t colon = line.find(':'), last = line.rfind(':');
        if (colon == std::string::npos || last == colon) continue;
        const std::string controllers = line.substr(colon + 1, last - colon - 1),
                          path = line.substr(last + 1);
        if (path.empty() || path == "/") continue;
        if (controllers.empty())
            bytes = std::min(bytes, limitInFile("/sys/fs/cgroup" + path + "/memory.max"));
        else if (controllers == "memory")
            bytes = std::min(
                bytes, limitInFile("/sys/fs/cgroup/memory" + path + "/memory.limit_in_bytes"));
    }
    return bytes;
}

}  // namespace

std::uint64_t memoryAvailable() {
    const long pages = ::sysconf(_SC_PHYS_PAGES), pageSize = ::sysconf(_SC_PAGE_SIZE);
    std::uint64_t bytes = pages > 0 && pageSize > 0 ? std::uint64_t(pages) * std::uint64_t(pageSize)
                                                    : std::uint64_t{16} << 30;
    for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
        rlimit limit{};
        if (::getrlimit(resource, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
            bytes = std::min<std::uint64_t>(bytes, limit.rlim_cur);
    }
    bytes = std::min(bytes, cgroupLimit());
    if (const char* mb = std::getenv("OITREF_MEMORY_MB")) {
        const std::string text = mb;
        std::uint64_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec != std::errc() || end != text.data() + text.size() || value == 0 ||
            value > (UINT64_MAX >> 20))
            throw SceneError("OITREF_MEMORY_MB: expected a positive whole number of MiB, got '" +
                             text + "'");
        bytes = std::min(bytes, value << 20);
    }
    return bytes;
}

}  // namespace oitref
