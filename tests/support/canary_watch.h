// A watch on a canary: a folder outside the one a test gives oitref, whose files the inputs aim
// at. Whatever any process does to them while the watch lives (opened, read, changed, created,
// deleted, moved) is seen through inotify, so that a test sees a file read outside the folders
// oitref may read, whatever its exit status says (docs/security.md).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace oitref::test {

// An inotify watch on a folder and on each file in it, from construction on: what any process
// does to them (opened, read, changed, created, deleted, moved) is a breach. The watcher itself
// touches nothing there once it watches; the one watching must not either.
class CanaryWatch {
public:
    explicit CanaryWatch(const std::filesystem::path& folder);
    ~CanaryWatch();
    CanaryWatch(const CanaryWatch&) = delete;
    CanaryWatch& operator=(const CanaryWatch&) = delete;

    // What was done since the watch began or the last call, one line per file and kind, e.g.
    // "opened /tmp/x-outside/quad.bin outside its folder".
    std::vector<std::string> breaches();

private:
    int fd_ = -1;
    std::map<int, std::filesystem::path> watched_;
};

}  // namespace oitref::test
