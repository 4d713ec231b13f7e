// MLAB: the k-buffer's core with the merge of the two farthest layers, made from its options
// (mlab.h).
#include "mlab.h"

namespace oitref {

std::unique_ptr<Strategy> makeMlab(const StrategyOptions& options) {
    return std::make_unique<KBufferStrategy>(int(options.integer(kMlabLayersOption)),
                                             KBufferOverflow::MergeFarthest);
}

}  // namespace oitref
