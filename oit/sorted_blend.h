// The geometry-sorting strategies: over blending after the application has sorted what it
// draws, back to front. Exact only where the sorted order is the per-pixel depth order.
//   sorted-object          draws sorted by their bounding box's centre, depth write off
//                          (seed 001 §2.3.1: "sort the objects by distance ... draw back to
//                          front"); wrong inside an object and where objects interleave
//   sorted-object-zwrite   the same with depth test and write on (osgTT's "depth sorted", seed
//                          002 §3.2): a fragment behind one drawn earlier is lost (§4.1, §4.6.2,
//                          §4.8)
//   sorted-triangle        every triangle sorted by its centroid (the painter's algorithm, the
//                          limit of geometry sorting, seed 000 §2.3); wrong where triangles
//                          intersect or overlap cyclically
// The sort is the application's, not the blend's: each registry row declares its DrawOrder and
// the pipeline sorts before binning (raster/draw_order.h); the blending is blend-unsorted's.
#pragma once

#include "blend_unsorted.h"

namespace oitref {

using SortedObjectStrategy = BlendUnsortedStrategy;
using SortedObjectDepthWriteStrategy = FramebufferBlendStrategy<OverBlend, true>;
using SortedTriangleStrategy = BlendUnsortedStrategy;

extern template class FramebufferBlendStrategy<OverBlend, true>;

}  // namespace oitref
