// A fuzz campaign: inputs made by a Mutator from a seed corpus, each run by `oitref validate`'s
// code in a child process (so that a crash, a hang or an allocation beyond the budget is seen,
// not suffered), its outcome judged as the command line's exit status. A finding is any outcome
// but 0 (rendered and validated) or 2 (refused as bad input with one line naming the problem):
// a signal, a timeout, exit 1 (a failure that bad input must not cause) or exit 3 (a strategy
// broke its guarantee against the ground truth); and, whatever the exit status, a file of the
// canary folder (outside the work folder, where no input may reach) opened, read or changed.
// Findings are saved with the command that replays them.
#pragma once

#include "tests/support/canary_watch.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace oitref::test {

// One input: the files to write into the work folder and the scene spec to validate. In file
// contents, link targets and the scene spec, {dir} stands for the work folder and {outside} for
// its canary folder (canaryFolder).
struct FuzzInput {
    std::vector<std::pair<std::string, std::string>> files;
    std::string scene;
    std::vector<std::pair<std::string, std::string>> links = {};  // symbolic links: name, target
    std::vector<std::string> fifos = {};                          // named pipes
    // Character devices that read as /dev/zero, made where this process may (as root).
    std::vector<std::string> devices = {};
    // The canary folder's files; when there are none, no canary folder is made.
    std::vector<std::pair<std::string, std::string>> outside = {};
};

struct FuzzReport {
    int inputs = 0, validated = 0, refused = 0;
    std::vector<std::string> findings;  // one line each, naming the saved input
    double seconds = 0;
};

// How one input ended, as the command line would have, and what it did outside its folder.
struct FuzzOutcome {
    int exitCode = -1;                  // when it exited
    int signal = 0;                     // when a signal ended it (SIGALRM: over the time limit)
    bool overMemory = false;            // killed (SIGKILL) for its resident memory
    std::string err;                    // its stderr
    std::vector<std::string> breaches;  // "opened FILE outside its folder", ...
    bool acceptable() const {
        return signal == 0 && (exitCode == 0 || exitCode == 2) && breaches.empty();
    }
    std::string describe() const;
};

// The folder beside `work` ("WORK-outside") whose files an input's URIs and links aim at: the
// input's containment is broken when any of them is touched.
std::filesystem::path canaryFolder(const std::filesystem::path& work);

// The folders the catalogue campaigns may read beyond an input's own (as a user would give them
// with --allow-path): the catalogue's meshes, which the work folder links to, and the Assimp
// samples (the engine scene's model).
std::vector<std::filesystem::path> catalogueRoots();

// Writes `input` into `work` (emptied first) and its canary folder, and validates its scene with
// `strategy` at 16x16 on the synchronous path, in a child process with $OITREF_MEMORY_MB=256,
// outside AddressSanitizer builds an address-space limit of 4 GiB, 4 GiB resident at most (it
// is killed beyond) and 60 s; files named inside files may lie in their own folder or under
// `allowedRoots`. The canary is watched while the child runs.
FuzzOutcome runIsolated(const FuzzInput& input, const std::string& strategy,
                        const std::filesystem::path& work,
                        const std::vector<std::filesystem::path>& allowedRoots);

// Runs `count` inputs from `make(i)`, the i-th validated with the i-th registered strategy in
// turn, in `work`; saves each finding's files (as WORK and WORK-outside) and replay command
// under fuzz-findings/NAME-I in the current folder.
FuzzReport runCampaign(const std::string& name, int count,
                       const std::function<FuzzInput(int)>& make, const std::filesystem::path& work,
                       const std::vector<std::filesystem::path>& allowedRoots);

// $OITREF_FUZZ_ITERATIONS if set (a longer campaign by hand), else `fallback`.
int fuzzIterations(int fallback);

}  // namespace oitref::test
