#include "renderer.h"

#include "registry.h"

#include "raster/executor.h"

#include <chrono>
#include <stdexcept>

namespace oitref {

RenderResult render(const FrameInput& input, const glm::vec4& background, Strategy& strategy,
                    const RenderOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const Executor executor(options.threads);
    RenderResult result;
    RenderStats& stats = result.stats;
    stats.width = input.view.width;
    stats.height = input.view.height;
    stats.threads = options.threads;

    const PreparedFrame frame = prepareFrame(input, executor, stats.timings);
    stats.geometry = frame.counters;
    strategy.beginFrame({input.view.width, input.view.height, background, options.threads});
    result.image = Image(input.view.width, input.view.height);
    stats.raster = runTiles(
        frame, executor, [&](TileWork& work) { strategy.renderTile(work, result.image); },
        stats.timings);
    stats.strategyBufferBytes = strategy.bufferBytes();
    stats.totalMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return result;
}

RenderResult render(const FrameInput& input, const glm::vec4& background,
                    std::string_view strategyId, const RenderOptions& options) {
    const StrategyEntry* entry = findStrategy(strategyId);
    if (!entry) throw std::invalid_argument("unknown strategy '" + std::string(strategyId) + "'");
    const auto strategy = entry->create();
    RenderResult r = render(input, background, *strategy, options);
    r.stats.strategy = std::string(strategyId);
    return r;
}

} // namespace oitref
