// The depth-writing blend of sorted-object-zwrite, instantiated once. The sort itself is the
// pipeline's (raster/draw_order.cpp), run before binning as an application sorts its draw list
// before submitting it; the registry rows only declare it.
#include "sorted_blend.h"

namespace oitref {

template class FramebufferBlendStrategy<OverBlend, true>;

}  // namespace oitref
