// The SIMD target the Highway kernels run on, for the whole process: the raster's lit rows
// (lit_rows.h) and the strategies' row kernels (oit/framebuffer_rows.h) alike. Highway picks the
// best target this CPU runs; the tests that compare the targets' bits and the benchmark that
// times one pin it.
#pragma once

#include <string>
#include <vector>

namespace oitref {

// Highway's names of the targets the kernels were compiled for that this CPU runs, best first,
// and the one in use (the pinned one, else the best).
std::vector<std::string> simdTargets();
std::string simdTarget();
// Pins target `name` (one of simdTargets()) from now on, or lets Highway choose the best again
// for "". Throws std::invalid_argument for another name, leaving the target as it was. Not to
// be called while a frame renders: the choice is global.
void useSimdTarget(const std::string& name);

}  // namespace oitref
