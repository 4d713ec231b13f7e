// The sort itself is the pipeline's (raster/draw_order.cpp), run before binning as an
// application sorts its draw list before submitting it; the strategies only ask for it.
#include "sorted_blend.h"

namespace oitref {

template class FramebufferBlendStrategy<OverBlend, DrawOrder::ObjectsBackToFront>;
template class FramebufferBlendStrategy<OverBlend, DrawOrder::ObjectsBackToFront, true>;
template class FramebufferBlendStrategy<OverBlend, DrawOrder::TrianglesBackToFront>;

}  // namespace oitref
