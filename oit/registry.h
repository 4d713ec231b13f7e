// The one table of strategies: id -> factory, with the line `oitref list` prints. Adding a
// strategy adds one row in registry.cpp.
#pragma once

#include "strategy.h"

#include <memory>
#include <span>
#include <string_view>

namespace oitref {

struct StrategyEntry {
    std::string_view id;       // the command-line name (DESIGN.md's catalogue)
    std::string_view summary;  // one line: what it does and whether it is exact
    std::string_view source;   // the seed section it follows
    std::unique_ptr<Strategy> (*create)();
};

std::span<const StrategyEntry> strategyRegistry();

// nullptr when no strategy has that id.
const StrategyEntry* findStrategy(std::string_view id);

}  // namespace oitref
