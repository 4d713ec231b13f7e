// `oitref composite DEEP.exr --out FLAT.exr`: a deep image composited exactly (deep_image.h),
// written as a flat EXR.
#pragma once

#include <filesystem>
#include <iosfwd>

namespace oitref {

struct CompositeCommandOptions {
    std::filesystem::path in, out;
};

// Exit code 0; throws InputError for a file that is not a deep image, or whose samples are out
// of order or overlap, before anything is written.
int runComposite(const CompositeCommandOptions& options, std::ostream& out);

}  // namespace oitref
