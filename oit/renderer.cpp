#include "renderer.h"

#include "registry.h"

#include "raster/executor.h"

#include <chrono>
#include <stdexcept>

namespace oitref {

RenderStats render(const FrameInput& input, const glm::vec4& background, Strategy& strategy,
                   const RenderOptions& options, Image& image) {
    const auto start = std::chrono::steady_clock::now();
    const Executor executor(options.threads);
    RenderStats stats;
    stats.width = input.view.width;
    stats.height = input.view.height;
    stats.threads = options.threads;

    const PreparedFrame frame = prepareFrame(input, executor, stats.timings);
    stats.geometry = frame.counters;
    strategy.beginFrame({input.view.width, input.view.height, background, options.threads});
    image.resize(input.view.width, input.view.height);
    stats.raster = runTiles(
        frame, executor, [&](TileWork& work) { strategy.renderTile(work, image); }, stats.timings);
    stats.strategyBufferBytes = strategy.bufferBytes();
    stats.totalMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

RenderStats render(const FrameInput& input, const glm::vec4& background,
                   std::string_view strategyId, const RenderOptions& options, Image& image) {
    const StrategyEntry* entry = findStrategy(strategyId);
    if (!entry) throw std::invalid_argument("unknown strategy '" + std::string(strategyId) + "'");
    const auto strategy = entry->create();
    RenderStats stats = render(input, background, *strategy, options, image);
    stats.strategy = std::string(strategyId);
    return stats;
}

RenderResult render(const FrameInput& input, const glm::vec4& background,
                    std::string_view strategyId, const RenderOptions& options) {
    RenderResult r;
    r.stats = render(input, background, strategyId, options, r.image);
    return r;
}

}  // namespace oitref
