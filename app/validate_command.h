// `oitref validate`: renders strategies and the ground truth of a scene, compares each strategy
// with it, prints one row per strategy, writes error heat maps, and fails when a strategy breaks
// the guarantee of its tolerance class (app/verdict.h) on some pixel.
#pragma once

#include "foreign_image.h"
#include "image_comparison.h"

#include "oit/strategy.h"
#include "shading/light_grid.h"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace oitref {

struct ValidateCommandOptions {
    std::string scene = "planes";
    std::string strategy = "all";  // empty: none (only --image)
    // Images made elsewhere, each validated as if it were a strategy against the first frame's
    // ground truth: read as `input` says (foreign_image.h), judged by `imageThresholds` with the
    // edge-ambiguous pixels excluded.
    std::vector<std::filesystem::path> images;
    ForeignImageOptions input;
    CompareThresholds imageThresholds = visibleThresholds();
    // A deep --image: print its samples and the truth's surfaces at this pixel.
    std::optional<std::pair<int, int>> debugPixel;
    std::optional<std::filesystem::path> out;  // heat maps and images, if given
    // The results document (validate_results.h, docs/results-schema.md) and its CSV table.
    std::optional<std::filesystem::path> json, csv;
    std::vector<std::string> command;  // argv, recorded in the results
    bool progress = false;             // a progress line on `err` (progress_bar.h)
    std::optional<int> width, height;
    // Frames of the scene's camera path to validate (default 1). With more than one, a second
    // table gives each strategy's error per frame and its popping: the change of its mean abs
    // error from one frame to the next (seed 001 Fig. 4.1).
    std::optional<int> frames;
    int firstFrame = 0;  // the first of the frames validated (an `oitref sweep` job's frame)
    int threads = 0;
    // A fixed absolute tolerance for the exact classes instead of the bound derived from float
    // rounding (oit/tolerance.h); finite and >= 0.
    std::optional<double> tolerance;
    // Holds approximate strategies to the exact class too: for scenes where one is exact by
    // construction (blend-unsorted on geometry submitted back to front).
    bool exact = false;
    // Exact within K layers: judge the pixels deeper than the array too.
    bool strict = false;
    ExecutionMode mode = ExecutionMode::TileParallel;
    StrategyOptions strategyOptions;
    LightGridSettings lightGrid;  // the strategies' light culling; the ground truth lights all
};

// The figures of the first frame are the main table; with --json or --csv every figure of every
// frame goes into the results file too, written atomically at the end. Exit code 0 when every
// strategy keeps its guarantee on every frame validated and every image passes, 3 when one does not
// (its row says FAIL, and the command that shows its worst pixel is printed).
int runValidate(const ValidateCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace oitref
