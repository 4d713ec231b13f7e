// A run's output folder, replaced as a whole or not at all (docs/reliability.md "Output").
//
// The run takes a lock next to the destination (a second run into the same folder is refused
// while it lives), writes its files into a hidden staging folder that it keeps locked, and on
// commit() makes the staging folder the complete new contents of the destination (the files of
// earlier runs that this run does not write, linked in, plus this run's) and switches the two
// folders in one atomic rename(2) (RENAME_EXCHANGE). A reader therefore sees the old set or the
// new set, never a mix; a crash before the switch leaves the old set, one after it the new. If
// the run fails, is interrupted (SIGINT, SIGTERM, SIGHUP: installInterruptCleanup) or is
// killed, the destination stays as it was; a killed run's staging folder is removed by the
// next run, which finds it unlocked.
#pragma once

#include <filesystem>
#include <string>

namespace oitref {

class StagedOutput {
public:
    // Throws std::invalid_argument when `destination` cannot be a folder (empty, or under a
    // file), cannot be written, or another run holds its lock, before anything is written.
    explicit StagedOutput(std::filesystem::path destination);
    ~StagedOutput();  // removes the staging folder and whatever is still in it
    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;

    // Where to write the file `name` during the run.
    std::filesystem::path path(const std::string& name) const { return staging_ / name; }
    // Replaces the destination's files with the staged ones, keeping the others, atomically.
    // Throws std::runtime_error (the destination unchanged) when a staged file's name is a
    // folder in the destination, and SceneError when it would replace a file the run read
    // (scenes/input_file.h).
    void commit();

    const std::filesystem::path& destination() const { return destination_; }

private:
    std::filesystem::path destination_;
    std::filesystem::path staging_;
    int lockFd_ = -1;     // the destination's lock, held for the run
    int stagingFd_ = -1;  // the staging folder, flock()ed while the run lives
};

// Blocks SIGINT, SIGTERM and SIGHUP in every thread and handles them on a thread of their own:
// it removes the live staging folders and exits with 128 + the signal (130, 143, 129). Call at
// the start of main(), before any other thread exists.
void installInterruptCleanup();

}  // namespace oitref
