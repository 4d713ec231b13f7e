// Guarding a sweep's folder (sweep_folder.h): no link and nothing but files and folders in it,
// and the manifest it belongs to recorded by its first shard and checked by every later run.
#include "sweep_folder.h"

#include "atomic_file.h"
#include "exit_status.h"
#include "printf.h"
#include "sweep_command.h"
#include "sweep_manifest.h"

#include "scenes/input_file.h"
#include "scenes/json_parse.h"
#include "scenes/scene_error.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace oitref {

namespace fs = std::filesystem;
using nlohmann::json;

// A sweep's folder may come from others (copied back from a cluster, unpacked from an archive)
// and the sweep writes into it: nothing in it may be a symbolic link, which a write would follow
// out of the folder (a planted jobs/ID.log truncated the file it named, a job's folder linked
// elsewhere took the job's images there), nor anything but files and folders.
void checkSweepFolder(const SweepCommandOptions& o) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(o.out, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::file_status status = it->symlink_status(ec);
        if (ec) break;
        if (fs::is_symlink(status))
            throw InputError(it->path().string() +
                             ": a symbolic link in the sweep's folder: the sweep writes there "
                             "and follows no link that a folder may hold; remove it");
        if (!fs::is_regular_file(status) && !fs::is_directory(status))
            throw InputError(it->path().string() + ": is " +
                             (fs::is_fifo(status)     ? "a FIFO (named pipe)"
                              : fs::is_socket(status) ? "a socket"
                              : fs::is_block_file(status) || fs::is_character_file(status)
                                  ? "a device"
                                  : "neither a file nor a folder") +
                             ", in the sweep's folder: only files and folders may be there");
    }
    if (ec) throw InputError(o.out.string() + ": cannot read the sweep's folder: " + ec.message());
}

// The manifest a sweep folder belongs to: recorded by its first shard, and every later shard
// and the merge must have the same, so that the results of two sweeps never mix.
void claimFolder(const SweepManifest& m, const SweepCommandOptions& o) {
    const fs::path file = o.out / "manifest.json";
    if (!fs::exists(file)) {
        // Only a folder of nothing else becomes a sweep's, since its files would be overwritten:
        // nothing but the sweep's own files and a scheduler's logs (*.log).
        for (const fs::directory_entry& e : fs::directory_iterator(o.out)) {
            const std::string name = e.path().filename().string();
            const bool log = name.size() > 4 && name.compare(name.size() - 4, 4, ".log") == 0;
            if (name != "jobs" && name != "manifest.json" && name.rfind(".manifest.", 0) != 0 &&
                !log)
                throw InputError(strprintf("%s holds files of its own (%s) and is not a sweep's "
                                           "folder: sweep into a new or empty one",
                                           o.out.c_str(), name.c_str()));
        }
        // Written beside, then linked in: of shards starting at once, exactly one claims it.
        const fs::path mine = o.out / (".manifest." + std::to_string(getpid()));
        writeTextFile(mine, m.source.dump(2) + "\n");
        const int linked = link(mine.c_str(), file.c_str());
        const int error = errno;
        fs::remove(mine);
        if (linked != 0 && error != EEXIST)
            throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(error));
    }
    const std::string text = readInputFile(
        containedPath(file, o.out, o.out.string(), "manifest record"), "manifest record");
    json recorded;
    try {
        recorded = parsePlainJson(text, file.string());
    } catch (const SceneError&) {
        recorded = nullptr;
    }
    if (recorded != m.source)
        throw InputError(strprintf("%s holds the sweep of another manifest (%s): sweep into "
                                   "another --out",
                                   o.out.c_str(), file.c_str()));
}

}  // namespace oitref
