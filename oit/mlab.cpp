// MLAB's options and guarantee, on the k-buffer's core with the merge of the two farthest
// layers (mlab.h).
#include "mlab.h"

namespace oitref {

Guarantee mlabGuarantee(const StrategyOptions& options) {
    return {ToleranceClass::ExactWithinLayers, int(options.integer(kMlabLayersOption))};
}

std::unique_ptr<Strategy> makeMlab(const StrategyOptions& options) {
    return std::make_unique<KBufferStrategy>(int(options.integer(kMlabLayersOption)),
                                             KBufferOverflow::MergeFarthest);
}

}  // namespace oitref
