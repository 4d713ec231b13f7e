// The multi-pass strategies' guarantee, their per-tile pass and cull counts reset each frame,
// and the report of the frame's passes and the mean per tile (multi_pass.h).
#include "multi_pass.h"

#include <algorithm>
#include <numeric>

namespace oitref {

Guarantee peelingGuarantee(const StrategyOptions& options) {
    const bool stored = options.choice(kPeelDepthFormatOption) != formatName(DepthFormat::D32F);
    return {options.integer(kPeelLayersOption) > 0 || stored ? ToleranceClass::Approximate
                                                             : ToleranceClass::Exact};
}

void MultiPassStrategy::beginFrame(const FrameSettings& settings) {
    TileTargetsStrategy::beginFrame(settings);
    const std::size_t tiles =
        std::size_t(TileGrid::forViewport(settings.width, settings.height).tileCount());
    passes_.assign(tiles, 0);
    culled_.assign(tiles, 0);
}

std::uint64_t MultiPassStrategy::culledTriangles() const {
    return std::accumulate(culled_.begin(), culled_.end(), std::uint64_t{0});
}

StrategyReport MultiPassStrategy::report() const {
    const double most = passes_.empty() ? 0.0 : *std::max_element(passes_.begin(), passes_.end());
    const double mean = passes_.empty() ? 0.0
                                        : std::accumulate(passes_.begin(), passes_.end(), 0.0) /
                                              double(passes_.size());
    StrategyReport r;
    r.counters = {{"transparent_passes_frame", most},
                  {"transparent_passes_tile_mean", mean},
                  {"peel_layers_limit", double(layers_)}};
    return r;
}

}  // namespace oitref
