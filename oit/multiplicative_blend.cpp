// Multiplicative blending (seed 002 §2.4.2, eq. 2.5; glBlendFunc(GL_ZERO, GL_SRC_COLOR)): the
// framebuffer is scaled by each transparent fragment's colour. Commutative; it only darkens,
// ignores alpha as a weight, and over a black background everything stays black (seed 002 §4.1).
#include "multiplicative_blend.h"

namespace oitref {

template class FramebufferBlendStrategy<MultiplicativeBlend>;

}  // namespace oitref
