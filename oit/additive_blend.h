// `additive`: colour += fragment colour, saturating at 1.
#pragma once

#include "framebuffer_blend.h"

namespace oitref {

struct AdditiveBlend {
    static constexpr RowOp kRowOp = RowOp::Additive;
    static glm::vec4 rowSource(const ShadedFragment& f) { return glm::vec4(f.color, f.alpha); }
    static glm::vec4 apply(const glm::vec4& destination, const ShadedFragment& f) {
        return compositing::additive(destination, glm::vec4(f.color, f.alpha));
    }
};

using AdditiveBlendStrategy = FramebufferBlendStrategy<AdditiveBlend>;
extern template class FramebufferBlendStrategy<AdditiveBlend>;

}  // namespace oitref
