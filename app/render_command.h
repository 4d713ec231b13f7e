// `oitref render` and `oitref reference`: render a scene with one strategy, all of them, or
// the Embree ground truth, and write, per strategy and frame, an EXR, a PNG and a JSON stats
// file, plus summary.json over the whole run.
#pragma once

#include "oit/strategy.h"
#include "shading/light_grid.h"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>

namespace oitref {

struct RenderCommandOptions {
    std::string scene = "planes";
    std::string strategy = "all";  // an id from the registry, or "all"; ignored for reference
    bool reference = false;        // render the Embree ground truth instead of strategies
    bool deep = false;             // reference: also write every pixel's surfaces (deep EXR)
    std::filesystem::path out = "out";
    std::optional<int> width, height;  // override the scene's resolution
    int threads = 0;                   // 0 = synchronous
    std::optional<int> frames;         // render only the first N frames of a camera path
    bool progress = false;             // a progress line on stderr (progress_bar.h)
    std::optional<std::pair<int, int>> debugPixel;  // print this pixel's fragments and values
    ExecutionMode mode = ExecutionMode::TileParallel;
    StrategyOptions strategyOptions;  // A-buffer budget, growth, post-sort array, saturation
    LightGridSettings lightGrid;      // the light-culling pass
};

// Returns the process exit code. Prints where the files went on `out`.
int runRender(const RenderCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace oitref
