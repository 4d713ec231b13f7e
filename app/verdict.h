// The verdict of `oitref validate` on one strategy's image: each pixel against the bound its
// tolerance class gives it (oit/registry.h, oit/tolerance.h), from the ground truth's AOVs
// (the magnitude that enters the composite, the brightest colour, the depth complexity).
#pragma once

#include "oit/registry.h"
#include "reference/reference_renderer.h"

#include <cstdint>
#include <optional>

namespace oitref {

struct VerdictOptions {
    bool strict = false;  // exact within K layers: the deeper pixels are judged too
    // A fixed absolute tolerance for every pixel of the exact classes instead of the derived
    // bound (the early-termination bound is added to it for the bounded class).
    std::optional<double> tolerance;
};

struct Verdict {
    Guarantee guarantee;
    bool pass = true;                 // always true for the approximate class
    std::uint64_t judged = 0;         // pixels held to a bound
    std::uint64_t overBound = 0;      // of them, those with a channel off by more
    std::uint64_t ambiguousOver = 0;  // of those, the edge-ambiguous (for information)
    double worstRatio = 0;            // the largest error / bound over the judged pixels
    int worstX = -1, worstY = -1;     // where
    // Exact within K layers: the pixels deeper than the array, and their largest error.
    std::uint64_t beyond = 0;
    double beyondMaxAbs = 0;
};

Verdict judge(const Image& image, const ReferenceResult& truth, const Guarantee& guarantee,
              const VerdictOptions& options);

}  // namespace oitref
