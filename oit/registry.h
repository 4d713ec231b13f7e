// The one table of strategies: id -> factory, with the line `oitref list` prints. Adding a
// strategy adds one row in registry.cpp.
#pragma once

#include "strategy.h"

#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace oitref {

// What a strategy guarantees against the ground truth, and so how `oitref validate` judges
// it (docs/reference.md "Tolerance classes"; the bounds are oit/tolerance.h's).
enum class ToleranceClass {
    Exact,  // every pixel within the float rounding of a composite (tolerance::exact)
    // Exact on every pixel whose transparent surfaces in front of the nearest opaque one fit
    // an array of K; deeper pixels are reported apart and fail only under --strict.
    ExactWithinLayers,
    // Within a derived bound: early termination at saturation t, (1 - t) C (plus rounding).
    Bounded,
    Approximate,  // its error figures are reported; regression thresholds live in the tests
};

struct Guarantee {
    ToleranceClass kind = ToleranceClass::Approximate;
    int layers = 0;         // ExactWithinLayers: K
    double saturation = 0;  // Bounded: t
};

struct StrategyEntry {
    std::string_view id;       // the command-line name (oit/README.md's table)
    std::string_view summary;  // one line: what it does and whether it is exact
    std::string_view source;   // the seed section it follows
    ToleranceClass tolerance;  // with the default options; guaranteeOf gives the parameters
    bool ignoresAlpha;  // its exact answer is the all-opaque reference (the `opaque` strategy)
    std::unique_ptr<Strategy> (*create)(const StrategyOptions&);
    // Exact only when it peels every layer: a layer limit (PeelOptions) makes it approximate.
    bool exactWithAllLayers = false;
};

std::span<const StrategyEntry> strategyRegistry();

// What the strategy guarantees with these options.
Guarantee guaranteeOf(const StrategyEntry& entry, const StrategyOptions& options);

// The class's name as `validate` prints it ("exact", "exact<=64", "bounded", "approximate").
std::string guaranteeName(const Guarantee& g);

// nullptr when no strategy has that id.
const StrategyEntry* findStrategy(std::string_view id);

// The id as a file name: '*' (the early-termination variants) becomes "-star", so that output
// files need no quoting in a shell.
std::string strategyFileStem(std::string_view id);

}  // namespace oitref
