// What one `oitref validate` run found: per strategy and frame, and per image made elsewhere,
// every figure its table prints, the verdicts, timings, memory and counters. It is the one model
// that the printed table, `--json` (docs/results-schema.md, a versioned schema) and `--csv` are
// written from, and what `oitref report` and `oitref sweep merge` read back (results_document.h).
#pragma once

#include "deep_compare.h"
#include "image_comparison.h"
#include "perceptual.h"
#include "verdict.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace oitref {

// The version of the results JSON. A change that removes or retypes a key, or changes what a
// figure means, increments it (docs/results-schema.md lists what each version changed).
inline constexpr int kResultsSchemaVersion = 1;

// Popping (seed 001 Fig. 4.1): the largest and the mean change of the mean abs error from one
// frame to the next; 0 for one frame.
struct Popping {
    double max = 0, mean = 0;
};
Popping popping(std::span<const double> meanAbsPerFrame);

// One strategy's render of one frame, against that frame's ground truth.
struct StrategyFrame {
    int frame = 0;
    ImageComparison error;  // per-channel error against the truth (tolerance 1/255)
    Verdict verdict;
    PerceptualScores perceptual;
    double ms = 0;           // the strategy's frame time
    double referenceMs = 0;  // the ground truth's frame time, for "x ref"
    double bytesPerPixel = 0;
    std::uint64_t strategyBufferBytes = 0;
    nlohmann::json stats;  // the render's stats (stats_json.h): timings, counters, light grid
    // The files written for this frame under --out, by role ("image", "exr", "error", "ssim",
    // "flip"), as names in the output folder.
    std::map<std::string, std::string> files;
};

struct StrategyResult {
    std::string id;
    Guarantee guarantee;
    std::vector<StrategyFrame> frames;  // frame 0 first
    Popping popping;
    bool pass = true;        // kept its guarantee on every frame
    nlohmann::json options;  // the options its registry row lists, with their values as typed
    std::string reproduce;   // the render command that shows its first failing pixel, or ""
};

// An image made elsewhere (validate --image), against the first frame's ground truth.
struct ImageResult {
    std::string name;  // the file's name: its row
    int frame = 0;     // the frame whose truth it is compared with: the first validated
    std::string file;  // as given
    std::string encoding;
    CompareThresholds thresholds;
    ImageComparison error;
    PerceptualScores perceptual;
    std::optional<DeepListComparison> lists;  // a deep image's surfaces against the truth's
    std::map<std::string, std::string> files;
    bool pass = true;
};

// The ground truth of one frame.
struct TruthFrame {
    int frame = 0;
    double ms = 0;
    std::uint64_t edgeAmbiguousPixels = 0;
    int maxDepthComplexity = 0;
    nlohmann::json stats;                      // referenceStatsJson
    std::map<std::string, std::string> files;  // "image", "exr", "depth_complexity"
};

struct ValidateResults {
    std::vector<std::string> command;  // argv as given
    std::string scene;
    int width = 0, height = 0;
    int frames = 1;  // validated, from firstFrame on
    int firstFrame = 0;
    int threads = 0;
    nlohmann::json options;  // the settings that decide the verdicts and the renders
    std::vector<TruthFrame> truth;
    std::vector<StrategyResult> strategies;
    std::vector<ImageResult> images;
    // The output folder the files are in: relative to the JSON file's folder when there is one,
    // else as given.
    std::optional<std::string> out;
    bool pass = true;
    int exitCode = 0;
};

// A strategy's tolerance class and verdict, as the "classes" list counts them.
struct ClassTally {
    ToleranceClass kind;
    std::string name;  // as printed: exact, exact<=K, bounded, approximate
    bool pass;
};
// Per class in the order of ToleranceClass: strategies and those that passed.
nlohmann::json classesJson(std::span<const ClassTally> tallies);
struct ValidateResults;
std::vector<ClassTally> classTallies(const ValidateResults& results);  // a strategy on all frames
std::string_view toleranceKindName(ToleranceClass kind);               // "exact_within_layers", ...
ToleranceClass toleranceKindNamed(std::string_view name);  // throws std::invalid_argument

// "pass", "fail" or, for the approximate class, "reported": a strategy's result word.
std::string_view resultWord(ToleranceClass kind, bool pass);

// A figure as the results document writes it: a number, or "inf", "-inf", "nan" (JSON has no
// such numbers); and read back, throwing InputError for anything else.
nlohmann::json figureJson(double value);
double figureValue(const nlohmann::json& figure);

// The results document (docs/results-schema.md). Numbers that are not finite (an infinite PSNR,
// a NaN pixel's error) are the strings "inf", "-inf" and "nan".
nlohmann::json resultsJson(const ValidateResults& results);

// One row per strategy or image and frame, the columns named in its first line
// (docs/results-schema.md "CSV").
std::string resultsCsv(const ValidateResults& results);

}  // namespace oitref
