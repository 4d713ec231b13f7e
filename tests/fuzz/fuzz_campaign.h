// A fuzz campaign: inputs made by a Mutator from a seed corpus, each run by `oitref validate`'s
// code in a child process (so that a crash, a hang or an allocation beyond the budget is seen,
// not suffered), its outcome judged as the command line's exit status. A finding is any outcome
// but 0 (rendered and validated) or 2 (refused as bad input with one line naming the problem):
// a signal, a timeout, exit 1 (a failure that bad input must not cause) or exit 3 (a strategy
// broke its guarantee against the ground truth). Findings are saved with the command that
// replays them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace oitref::test {

// One input: the files to write into the work folder and the scene spec to validate.
struct FuzzInput {
    std::vector<std::pair<std::string, std::string>> files;
    std::string scene;  // {dir} stands for the work folder
};

struct FuzzReport {
    int inputs = 0, validated = 0, refused = 0;
    std::vector<std::string> findings;  // one line each, naming the saved input
    double seconds = 0;
};

// How one input ended, as the command line would have.
struct FuzzOutcome {
    int exitCode = -1;  // when it exited
    int signal = 0;     // when a signal ended it (SIGALRM: over the time limit)
    std::string err;    // its stderr
    bool acceptable() const { return signal == 0 && (exitCode == 0 || exitCode == 2); }
    std::string describe() const;
};

// Writes `input` into `work` (emptied first) and validates its scene with `strategy` at 16x16 on
// the synchronous path, in a child process with $OITREF_MEMORY_MB=256, outside
// AddressSanitizer builds an address-space limit of 4 GiB, and 60 s.
FuzzOutcome runIsolated(const FuzzInput& input, const std::string& strategy,
                        const std::filesystem::path& work);

// Runs `count` inputs from `make(i)`, the i-th validated with the i-th registered strategy in
// turn, in `work`; saves each finding's files and replay command under fuzz-findings/NAME-I in
// the current folder.
FuzzReport runCampaign(const std::string& name, int count,
                       const std::function<FuzzInput(int)>& make,
                       const std::filesystem::path& work);

// $OITREF_FUZZ_ITERATIONS if set (a longer campaign by hand), else `fallback`.
int fuzzIterations(int fallback);

}  // namespace oitref::test
