// `render --debug-pixel X,Y`'s printouts (validate's is deep_compare.h's describeDeepPixel): the
// pipeline's fragments at the pixel and their exact composite (oit/pixel_probe.h), the reference's
// candidate triangles there, and each render's value, error and AOVs there on its row.
#pragma once

#include "output_channels.h"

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

// The end of a render's row at pixel (x, y): its value, its largest channel error against the
// probe's exact composite, and the AOVs the frame has there (output_channels.h), without the
// newline.
void printPixelValues(const FrameChannels& channels, int x, int y, const PixelProbe& probe,
                      std::ostream& out);

}  // namespace oitref
