// Hybrid transparency: the k-buffer's core with a weighted-average tail, made from its options
// (hybrid.h).
#include "hybrid.h"

namespace oitref {

std::unique_ptr<Strategy> makeHybrid(const StrategyOptions& options) {
    return std::make_unique<KBufferStrategy>(int(options.integer(kHybridKOption)),
                                             KBufferOverflow::TailAverage);
}

}  // namespace oitref
