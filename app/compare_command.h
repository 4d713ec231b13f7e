// `oitref compare A B`: error figures between an image under test and a reference, the worst
// pixel, pass/fail thresholds in the style of OpenImageIO's idiff, and optionally an error heat
// map, as one command (the comparison itself is image_comparison.h's). Either image may come from
// another program (app/foreign_image.h).
#pragma once

#include "foreign_image.h"
#include "image_comparison.h"

#include <filesystem>
#include <iosfwd>
#include <optional>

namespace oitref {

struct CompareCommandOptions {
    std::filesystem::path a, b;  // the image under test, the reference
    CompareThresholds thresholds;
    ForeignImageOptions input;  // how to read A
    std::optional<std::filesystem::path> diff;
};

// Prints the figures and the verdict. Exit code: 0 when the comparison passes (a warning
// included), 3 when it fails.
int runCompare(const CompareCommandOptions& options, std::ostream& out);

}  // namespace oitref
