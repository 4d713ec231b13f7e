// `blend-unsorted`: over blending in submission order, depth write off.
#pragma once

#include "framebuffer_blend.h"

namespace oitref {

struct OverBlend {
    static constexpr RowOp kRowOp = RowOp::Over;
    static glm::vec4 rowSource(const ShadedFragment& f) { return f.premultiplied(); }
    static glm::vec4 apply(const glm::vec4& destination, const ShadedFragment& f) {
        return compositing::over(f.premultiplied(), destination);
    }
};

using BlendUnsortedStrategy = FramebufferBlendStrategy<OverBlend>;
extern template class FramebufferBlendStrategy<OverBlend>;

}  // namespace oitref
