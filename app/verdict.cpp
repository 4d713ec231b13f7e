// Per-pixel judging by tolerance class (verdict.h).
#include "verdict.h"

#include "oit/tolerance.h"

#include <algorithm>
#include <cmath>

namespace oitref {

Verdict judge(const Image& image, const ReferenceResult& truth, const Guarantee& guarantee,
              const VerdictOptions& options) {
    Verdict v;
    v.guarantee = guarantee;
    if (guarantee.kind == ToleranceClass::Approximate) return v;
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        const std::uint32_t layers = truth.image.transparentCount[i];
        double error[4];
        for (int c = 0; c < 4; ++c)
            error[c] = std::abs(double(image.color[i][c]) - double(truth.image.color[i][c]));
        if (guarantee.kind == ToleranceClass::ExactWithinLayers &&
            layers > std::uint32_t(guarantee.layers)) {
            ++v.beyond;
            for (const double e : error)
                v.beyondMaxAbs = std::isnan(e) ? e : std::max(v.beyondMaxAbs, e);
            if (!options.strict) continue;
        }
        const double rounding =
            options.tolerance.value_or(tolerance::exact(layers + 1, double(truth.magnitude[i])));
        double worst = 0;
        for (int c = 0; c < 4; ++c) {
            double bound = rounding;
            if (guarantee.kind == ToleranceClass::Bounded)
                bound += tolerance::earlyTermination(guarantee.saturation,
                                                     c == 3 ? 1.0 : double(truth.brightest[i]));
            // A NaN error is over every bound, and so is any error over a zero bound (a fixed
            // --tolerance 0 admits the exact value only).
            const double ratio = std::isnan(error[c]) ? INFINITY
                                 : bound > 0          ? error[c] / bound
                                 : error[c] > 0       ? INFINITY
                                                      : 0.0;
            worst = std::max(worst, ratio);
        }
        ++v.judged;
        if (worst > 1.0) {
            ++v.overBound;
            v.ambiguousOver += truth.edgeAmbiguous[i];
        }
        if (worst > v.worstRatio || v.worstX < 0) {
            v.worstRatio = worst;
            v.worstX = int(i % std::size_t(image.width));
            v.worstY = int(i / std::size_t(image.width));
        }
    }
    v.pass = v.overBound == 0;
    return v;
}

}  // namespace oitref
