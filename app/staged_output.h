// A run's output folder, filled only when the run succeeds. Files are written into a hidden
// staging folder (inside the destination if it exists, else in its nearest existing ancestor)
// and moved in by commit(); if the run fails first, the staging folder is removed and the
// destination is left as it was (or not created at all). Files of earlier runs that this run
// does not write are left in place.
#pragma once

#include <filesystem>
#include <string>

namespace oitref {

class StagedOutput {
public:
    // Throws std::invalid_argument when `destination` cannot be a folder (empty, or under a
    // file), before anything is written.
    explicit StagedOutput(std::filesystem::path destination);
    ~StagedOutput();  // removes the staging folder and whatever is still in it
    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;

    // Where to write the file `name` during the run.
    std::filesystem::path path(const std::string& name) const { return staging_ / name; }
    // Moves every staged file into the destination, replacing files of the same name.
    void commit();

    const std::filesystem::path& destination() const { return destination_; }

private:
    std::filesystem::path destination_;
    std::filesystem::path staging_;
};

}  // namespace oitref
