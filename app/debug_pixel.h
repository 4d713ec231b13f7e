// `render --debug-pixel X,Y`'s printouts: the pipeline's fragments at the pixel and their exact
// composite (oit/pixel_probe.h), and the reference's candidate triangles there.
#pragma once

#include "oit/pixel_probe.h"
#include "reference/reference_renderer.h"

#include <ostream>
#include <vector>

namespace oitref {

// Every fragment the pipeline made at pixel (x, y) of `frame`, nearest first, and the front-to-
// back accumulation that composites them.
void printProbe(const PixelProbe& p, int x, int y, int frame, std::ostream& out);

// The reference's candidates at the debug pixel: every set-up triangle whose cover contains
// the pixel centre, its edge values there and what the fill rule and the material made of it.
void printDebugCandidates(const std::vector<DebugCandidate>& candidates, std::ostream& out);

}  // namespace oitref
