// Additive blending (seed 002 §2.4.1, eq. 2.4; glBlendFunc(GL_ONE, GL_ONE)): the framebuffer gains
// each transparent fragment's colour. Commutative, so the order of arrival does not matter, but
// it ignores alpha as a weight, brightens with every layer and saturates at 1 (seed 002 §4.1).
#include "additive_blend.h"

namespace oitref {

template class FramebufferBlendStrategy<AdditiveBlend>;

}  // namespace oitref
