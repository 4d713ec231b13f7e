// `oitref report RESULTS.json ...`: one self-contained HTML page from results documents
// (docs/results-schema.md), per scene the error table, the plots of error against time and
// memory (and per frame, for a camera path), the reference and every strategy side by side with
// a wipe and a flip comparison, and the error, SSIM, FLIP and depth-complexity heat maps.
// Every image is embedded; the page loads nothing from anywhere (docs/report.md).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace oitref {

struct ReportCommandOptions {
    std::vector<std::filesystem::path> results;  // results JSON files, in page order
    std::filesystem::path out = "report.html";
    std::string title = "oitref report";
};

// Writes the page atomically. Throws InputError naming the file for one that is not a
// well-formed results document or names an image that is missing, and for an --out that
// cannot be written, before reading any image. Returns the exit code (0).
int runReport(const ReportCommandOptions& options, std::ostream& out);

}  // namespace oitref
