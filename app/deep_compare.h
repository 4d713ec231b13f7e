// A deep image's lists of surfaces against the ground truth's, pixel by pixel: the missing, extra
// and misordered surfaces that `validate --image FILE.exr` counts for another renderer's deep EXR
// (deep_image.h reads it), and one pixel's lists printed for --debug-pixel.
#pragma once

#include "deep_image.h"

#include <cstdint>
#include <span>
#include <string>

namespace oitref {

// A deep image's lists against the truth's (referenceDeepImage), pixel by pixel. A list is the
// samples up to the first opaque one (alpha >= 1), without the background sample. Surfaces are
// matched by (drawIndex, primitiveId) where the image has those channels, else by (objectId,
// primitiveId), else only counted. Missing: in the truth's list, not in the image's; extra: the
// other way round; misordered: matched surfaces that must move for the image's order to be the
// truth's (those outside a longest common ordering).
struct DeepListComparison {
    enum class Matching { DrawAndPrimitive, ObjectAndPrimitive, CountOnly } matching;
    std::uint64_t pixelsDiffering = 0;  // pixels not excluded whose lists differ
    std::uint64_t excludedDiffering = 0;
    std::uint64_t missing = 0, extra = 0, misordered = 0;
    int firstX = -1, firstY = -1;  // the first differing pixel not excluded, in row order
};

DeepListComparison compareDeepLists(const DeepImage& image, const DeepImage& truth,
                                    std::span<const std::uint8_t> exclude);

// One pixel's list of each, for --debug-pixel: a line per sample (Z, colour, alpha, ids).
std::string describeDeepPixel(const DeepImage& image, std::size_t pixel);

}  // namespace oitref
