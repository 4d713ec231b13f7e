// Hybrid transparency's options and guarantee, on the k-buffer's core with a weighted-average
// tail (hybrid.h).
#include "hybrid.h"

namespace oitref {

Guarantee hybridGuarantee(const StrategyOptions& options) {
    return {ToleranceClass::ExactWithinLayers, int(options.integer(kHybridKOption))};
}

std::unique_ptr<Strategy> makeHybrid(const StrategyOptions& options) {
    return std::make_unique<KBufferStrategy>(int(options.integer(kHybridKOption)),
                                             KBufferOverflow::TailAverage);
}

}  // namespace oitref
