// `multiplicative`: colour *= fragment colour.
#pragma once

#include "framebuffer_blend.h"

namespace oitref {

struct MultiplicativeBlend {
    static constexpr RowOp kRowOp = RowOp::Multiplicative;
    static glm::vec4 rowSource(const ShadedFragment& f) { return glm::vec4(f.color, f.alpha); }
    static glm::vec4 apply(const glm::vec4& destination, const ShadedFragment& f) {
        return compositing::multiplicative(destination, glm::vec4(f.color, f.alpha));
    }
};

using MultiplicativeBlendStrategy = FramebufferBlendStrategy<MultiplicativeBlend>;
extern template class FramebufferBlendStrategy<MultiplicativeBlend>;

}  // namespace oitref
