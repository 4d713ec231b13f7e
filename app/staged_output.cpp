#include "staged_output.h"

#include <random>

namespace oitref {

namespace fs = std::filesystem;

namespace {

// The nearest folder that already exists on the way to `p`: staging there creates nothing
// that a failed run would have to clean up, and keeps the final renames on one file system.
fs::path nearestExistingFolder(fs::path p) {
    p = fs::absolute(p);
    while (!fs::is_directory(p) && p.has_parent_path() && p.parent_path() != p) p = p.parent_path();
    return p;
}

}  // namespace

StagedOutput::StagedOutput(fs::path destination) : destination_(fs::absolute(destination)) {
    if (fs::exists(destination_) && !fs::is_directory(destination_))
        throw std::runtime_error(destination_.string() + " exists and is not a folder");
    std::random_device rd;
    staging_ = nearestExistingFolder(destination_.parent_path()) /
               (".oitref-staging-" + std::to_string(rd() & 0xffffff));
    fs::create_directory(staging_);
}

StagedOutput::~StagedOutput() {
    std::error_code ec;
    fs::remove_all(staging_, ec);
}

void StagedOutput::commit() {
    fs::create_directories(destination_);
    for (const fs::directory_entry& e : fs::directory_iterator(staging_))
        fs::rename(e.path(), destination_ / e.path().filename());
}

}  // namespace oitref
