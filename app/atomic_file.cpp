// The file helpers of atomic_file.h: a temporary file beside the target renamed over it, and the
// checks of output paths made before a run writes anything.
#include "atomic_file.h"

#include "exit_status.h"

#include "scenes/input_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>

#include <unistd.h>

namespace oitref {

namespace {

namespace fs = std::filesystem;

// A temporary name next to the target, so that the final rename stays on one file system.
fs::path temporaryPath(const fs::path& file) {
    std::random_device rd;
    // Hidden, unique, and with the same extension, which OpenImageIO picks the format by.
    std::string name = ".";
    name += file.filename().string();
    name += ".tmp";
    name += std::to_string(rd() & 0xffffff);
    name += file.extension().string();
    return file.parent_path() / name;
}

}  // namespace

void writeAtomically(const fs::path& file, const std::function<void(const fs::path&)>& write) {
    checkNotAnInput(file, "the output");
    const fs::path tmp = temporaryPath(file);
    try {
        write(tmp);
        fs::rename(tmp, file);
    } catch (const std::bad_alloc&) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    } catch (const std::exception& e) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw std::runtime_error("cannot write " + file.string() + ": " + e.what());
    }
}

void writeTextFile(const fs::path& file, const std::string& text) {
    writeAtomically(file, [&](const fs::path& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.close();
        if (!out) throw std::runtime_error(std::strerror(errno));
    });
}

fs::path normalPath(const fs::path& path) {
    const fs::path n = fs::absolute(path).lexically_normal();
    return n.has_filename() ? n : n.parent_path();
}

void checkWritableFile(const fs::path& file, const std::string& what,
                       const std::optional<fs::path>& madeLater) {
    std::error_code ec;
    if (file.empty() || !file.has_filename() || fs::is_directory(file, ec))
        throw InputError(what + " " + file.string() + ": expected a file name, not a folder");
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    if (madeLater && normalPath(folder) == normalPath(*madeLater)) return;
    if (!fs::is_directory(folder, ec) || access(folder.c_str(), W_OK | X_OK) != 0)
        throw InputError(what + " " + file.string() + ": the folder " + folder.string() +
                         " does not exist or cannot be written");
}

}  // namespace oitref
