// The process-wide SIMD target of the Highway kernels (simd_target.h), pinned through Highway's
// own test hook, the way it offers to pin one.
#include "simd_target.h"

#include <hwy/targets.h>

#include <cstdint>
#include <stdexcept>

namespace oitref {

namespace {
std::int64_t pinned = 0;  // the target useSimdTarget pinned; 0: Highway's own choice
}  // namespace

std::vector<std::string> simdTargets() {
    hwy::SetSupportedTargetsForTest(0);  // every target, whatever is pinned
    std::vector<std::string> names;
    for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
        names.emplace_back(hwy::TargetName(t));
    hwy::SetSupportedTargetsForTest(pinned);
    return names;
}

// Highway numbers its targets best first: the lowest bit is the best.
std::string simdTarget() {
    return pinned != 0 ? hwy::TargetName(pinned) : simdTargets().front();
}

// An unknown name leaves the target as it was.
void useSimdTarget(const std::string& name) {
    std::int64_t chosen = 0;
    if (!name.empty()) {
        hwy::SetSupportedTargetsForTest(0);
        for (const std::int64_t t : hwy::SupportedAndGeneratedTargets())
            if (name == hwy::TargetName(t)) chosen = t;
        if (chosen == 0) {
            hwy::SetSupportedTargetsForTest(pinned);
            throw std::invalid_argument("unknown SIMD target '" + name + "'");
        }
    }
    pinned = chosen;
    hwy::SetSupportedTargetsForTest(chosen);
    hwy::GetChosenTarget().Update(hwy::SupportedTargets());
}

}  // namespace oitref
