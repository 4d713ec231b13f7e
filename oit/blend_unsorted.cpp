// Unsorted alpha blending (seed 002 §2.3, eq. 2.1; osgTT's "delayed blend", §3.2): transparent
// fragments are put over the framebuffer in the order they arrive, with the depth test against
// opaque surfaces on and depth write off. Exact only where the submission order happens to be
// back to front; the planes scene in f2b order shows how wrong it is otherwise.
#include "blend_unsorted.h"

namespace oitref {

template class FramebufferBlendStrategy<OverBlend>;

}  // namespace oitref
