// The one table of strategies: each row is every fact about one strategy (its id, the line
// `oitref list` prints, its source, guarantee, factory, options, and what it asks of the
// renderer). Adding a strategy adds its file pair and one row in registry.cpp (oit/README.md
// "Adding a strategy").
#pragma once

#include "strategy.h"

#include "raster/draw_order.h"
#include "tolerance.h"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

struct StrategyEntry {
    std::string_view id;       // the command-line name (oit/README.md's table)
    std::string_view summary;  // one line: what it does and whether it is exact
    std::string_view source;   // the seed section or paper it follows
    // What it guarantees with these options (its tolerance rule, declared beside it).
    Guarantee (*guarantee)(const StrategyOptions&);
    bool ignoresAlpha = false;  // its exact answer is the all-opaque reference (`opaque`)
    std::unique_ptr<Strategy> (*create)(const StrategyOptions&);
    std::span<const OptionSpec* const> options = {};  // the options it reads
    // The option that sizes what it keeps per pixel (layers, nodes, moments, samples) or, for
    // peeling, its passes: one of `options`, what bench/tradeoff.py sweeps (from `oitref list
    // --json`). None: the strategy is in the sweep only with its defaults.
    const OptionSpec* sizedBy = nullptr;

    // What it asks of the renderer:
    // the order the application draws its triangles in (the sorting strategies sort on the
    // "CPU" before drawing; raster/draw_order.h);
    DrawOrder drawOrder = DrawOrder::Submission;
    // whether it runs in ExecutionMode::Contended (Strategy::insertTile and resolveTile);
    bool contended = false;
    // whether it lights at resolve from the frame's light grid (FrameGeometry::lightGrid): the
    // renderer builds the grid only for such strategies;
    bool lightGrid = false;
    // whether it records each pixel's surfaces into FrameSettings::deep (`render --deep`).
    bool deep = false;
};

// The guarantee of a strategy whose class no option changes.
template <ToleranceClass C> Guarantee fixedGuarantee(const StrategyOptions&) {
    return {C};
}

// Exact within the K layers that option `kLayers` sets (the k-buffer family, the post-sort
// array): one rule, where each strategy wrote its own.
template <const OptionSpec& kLayers> Guarantee layersGuarantee(const StrategyOptions& options) {
    return {ToleranceClass::ExactWithinLayers, int(options.integer(kLayers))};
}

std::span<const StrategyEntry> strategyRegistry();

// What the strategy guarantees with these options.
inline Guarantee guaranteeOf(const StrategyEntry& entry, const StrategyOptions& options) {
    return entry.guarantee(options);
}

// Every option of the registered strategies, each once, in the order of the registry.
std::span<const OptionSpec* const> strategyOptionSpecs();

// nullptr when no strategy has an option of that name.
const OptionSpec* findStrategyOption(std::string_view name);

// The ids of the strategies that read the option.
std::vector<std::string_view> strategiesReading(const OptionSpec& spec);

// The class's name as `validate` prints it ("exact", "exact<=64", "bounded", "approximate").
std::string guaranteeName(const Guarantee& g);

// nullptr when no strategy has that id.
const StrategyEntry* findStrategy(std::string_view id);

// The id as a file name: '*' (the early-termination variants) becomes "-star", so that output
// files need no quoting in a shell.
std::string strategyFileStem(std::string_view id);

}  // namespace oitref
