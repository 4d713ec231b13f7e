// The frame driver: the raster pipeline's geometry stages, then the strategy on every tile.
#include "renderer.h"

#include "registry.h"

#include "raster/executor.h"

#include <chrono>
#include <stdexcept>

namespace oitref {

Renderer::Renderer(const RenderOptions& options)
    : options_(options), executor_(std::make_unique<Executor>(options.threads)) {}

Renderer::~Renderer() = default;

RenderStats Renderer::render(const FrameInput& input, const glm::vec4& background,
                             Strategy& strategy, Image& image) {
    const auto start = std::chrono::steady_clock::now();
    RenderStats stats;
    stats.width = input.view.width;
    stats.height = input.view.height;
    stats.threads = options_.threads;

    prepareFrame(input, *executor_, stats.timings, frame_);
    stats.geometry = frame_.counters;
    strategy.beginFrame({input.view.width, input.view.height, background, options_.threads});
    {
        // Reported apart: a new image's first touch costs page faults that no stage owns.
        const auto t0 = std::chrono::steady_clock::now();
        image.resize(input.view.width, input.view.height);
        stats.imageAllocMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
    }
    stats.raster = runTiles(
        frame_, *executor_, [&](TileWork& work) { strategy.renderTile(work, image); },
        stats.timings);
    stats.strategyBufferBytes = strategy.bufferBytes();
    stats.totalMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

RenderStats Renderer::render(const FrameInput& input, const glm::vec4& background,
                             std::string_view strategyId, Image& image) {
    const StrategyEntry* entry = findStrategy(strategyId);
    if (!entry) throw std::invalid_argument("unknown strategy '" + std::string(strategyId) + "'");
    const auto strategy = entry->create();
    RenderStats stats = render(input, background, *strategy, image);
    stats.strategy = std::string(strategyId);
    return stats;
}

RenderResult render(const FrameInput& input, const glm::vec4& background,
                    std::string_view strategyId, const RenderOptions& options) {
    RenderResult r;
    r.stats = Renderer(options).render(input, background, strategyId, r.image);
    return r;
}

}  // namespace oitref
