// The strategy registry: the one table of ids, summaries, seed sections and factories.
#include "registry.h"

#include "additive_blend.h"
#include "blend_unsorted.h"
#include "multiplicative_blend.h"
#include "opaque.h"

#include <array>

namespace oitref {

namespace {

template <class S> std::unique_ptr<Strategy> make() {
    return std::make_unique<S>();
}

constexpr std::array kStrategies = {
    StrategyEntry{"opaque", "z-buffer only, alpha ignored (exact for opaque scenes)",
                  "002 §4 \"None\"", ToleranceClass::Exact, true, &make<OpaqueStrategy>},
    StrategyEntry{"blend-unsorted",
                  "over blending in submission order (exact only if drawn back to front)",
                  "002 §2.3, §3.2 \"delayed blend\"", ToleranceClass::Approximate, false,
                  &make<BlendUnsortedStrategy>},
    StrategyEntry{"additive",
                  "colour += fragment colour, saturating (approximate, order-independent)",
                  "002 §2.4.1", ToleranceClass::Approximate, false, &make<AdditiveBlendStrategy>},
    StrategyEntry{"multiplicative", "colour *= fragment colour (approximate, order-independent)",
                  "002 §2.4.2", ToleranceClass::Approximate, false,
                  &make<MultiplicativeBlendStrategy>},
};

}  // namespace

std::span<const StrategyEntry> strategyRegistry() {
    return kStrategies;
}

const StrategyEntry* findStrategy(std::string_view id) {
    for (const StrategyEntry& e : kStrategies)
        if (e.id == id) return &e;
    return nullptr;
}

}  // namespace oitref
