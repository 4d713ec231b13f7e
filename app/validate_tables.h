// What `oitref validate` prints: the scene's line and the table's head, a strategy's row of the
// main table and what its tolerance class has to say, SSIM's column, the verdict by class, and
// the temporal-stability table.
#pragma once

#include "perceptual.h"
#include "validate_command.h"
#include "validate_results.h"

#include <iosfwd>
#include <string>

namespace oitref {

struct ReferenceStats;
struct Scene;

// The line on the scene and the ground truth, and the main table's head.
void printTableHead(const std::string& sceneName, const Scene& scene, int threads,
                    const ReferenceStats& reference, std::ostream& out);

// SSIM's column: its mean on luminance, or - where it does not apply.
std::string ssimText(const PerceptualScores& p);

// A strategy's row of the main table (the first frame) and what its class has to say.
void printStrategyRow(const StrategyResult& s, const StrategyFrame& r,
                      const ValidateCommandOptions& o, std::ostream& out);

// "verdict by class:" over every frame (the results' "classes") and the images.
void printClassSummary(const ValidateResults& results, std::ostream& out);

// The temporal-stability table: every strategy's mean abs error per frame and its popping
// (seed 001 Fig. 4.1), with the frames where it broke its guarantee.
void printTemporalTable(const ValidateResults& results, std::ostream& out);

}  // namespace oitref
