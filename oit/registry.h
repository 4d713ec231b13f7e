// The one table of strategies: id -> factory, with the line `oitref list` prints. Adding a
// strategy adds one row in registry.cpp.
#pragma once

#include "strategy.h"

#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace oitref {

// How `oitref validate` judges a strategy against the ground truth.
enum class ToleranceClass {
    Exact,        // max abs error <= 1e-5 on every pixel that is not edge-ambiguous, or it fails
    Approximate,  // its error figures are reported; regression thresholds live in the tests
};

struct StrategyEntry {
    std::string_view id;       // the command-line name (DESIGN.md's catalogue)
    std::string_view summary;  // one line: what it does and whether it is exact
    std::string_view source;   // the seed section it follows
    ToleranceClass tolerance;
    bool ignoresAlpha;  // its exact answer is the all-opaque reference (the `opaque` strategy)
    std::unique_ptr<Strategy> (*create)(const StrategyOptions&);
    // Exact only when it peels every layer: a layer limit (PeelOptions) makes it approximate.
    bool exactWithAllLayers = false;
};

std::span<const StrategyEntry> strategyRegistry();

// The class the strategy is judged by with these options.
ToleranceClass toleranceClass(const StrategyEntry& entry, const StrategyOptions& options);

// nullptr when no strategy has that id.
const StrategyEntry* findStrategy(std::string_view id);

// The id as a file name: '*' (the early-termination variants) becomes "-star", so that output
// files need no quoting in a shell.
std::string strategyFileStem(std::string_view id);

}  // namespace oitref
