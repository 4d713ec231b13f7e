// Images made elsewhere (validate --image): read, flat or deep, and each judged as a row of the
// table against the ground truth of the frame, with its surface lists for a deep one.
#pragma once

#include "deep_image.h"
#include "foreign_image.h"
#include "validate_command.h"
#include "validate_files.h"
#include "validate_results.h"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <vector>

namespace oitref {

class Executor;
struct Draw;
struct ReferenceResult;
struct Scene;

// An image made elsewhere: flat, or deep with its exact composite as the flat image.
struct OutsideImage {
    ForeignImage flat;
    std::optional<DeepImage> deep;
};

// The --image files in their order, read and checked before anything renders (InputError for
// two of the same name: their rows and heat maps would be one).
std::vector<OutsideImage> readOutsideImages(const std::vector<std::filesystem::path>& files,
                                            const ForeignImageOptions& input);

// One row of the table for an image made elsewhere, against the composited truth `reference`
// of `frame`; true in its `pass` when it passes.
ImageResult validateImage(const OutsideImage& outside, const Scene& scene,
                          const std::vector<Draw>& draws, const ReferenceResult& reference,
                          const PerceptualReference& truthSeen, int frame,
                          const ValidateCommandOptions& o, OutputFiles& files,
                          const Executor& executor, std::ostream& out);

}  // namespace oitref
