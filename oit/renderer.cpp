// The frame driver: the raster pipeline's geometry stages, the light-culling pass for the
// strategies that light from a grid, then the strategy on every tile.
#include "renderer.h"

#include "raster/tile_progress.h"

#include "registry.h"

#include "raster/executor.h"
#include "raster/light_grid_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace oitref {

namespace {

// A strategy that keeps asking for another pass is broken; the renderer stops it.
constexpr int kMaxPasses = 8;

constexpr const char* kNoDeep =
    "this strategy keeps no per-pixel lists to write as a deep image (only the A-buffer "
    "strategies do)";

constexpr const char* kNoContendedMode =
    "this strategy has no contended mode (only the A-buffer strategies insert with atomics or "
    "locks)";

// The least and greatest view distance of the set-up triangles' vertices ({0, 0} for none):
// after clipping, within the camera's planes.
std::pair<double, double> viewDistanceRange(std::span<const SetupTriangle> triangles) {
    if (triangles.empty()) return {0.0, 0.0};
    float nearest = INFINITY, farthest = -INFINITY;
    for (const SetupTriangle& t : triangles)
        for (const float d : t.viewDepth) {
            nearest = std::min(nearest, d);
            farthest = std::max(farthest, d);
        }
    return {nearest, farthest};
}

}  // namespace

Renderer::Renderer(const RenderOptions& options)
    : options_(options), executor_(std::make_unique<Executor>(options.threads)),
      inOrder_(std::make_unique<Executor>(0)) {}

Renderer::~Renderer() = default;

RenderStats Renderer::render(const FrameInput& input, const glm::vec4& background,
                             std::string_view strategyId, Image& image, DeepFrame* deep) {
    const auto start = std::chrono::steady_clock::now();
    // Not a structured binding: Clang 14 (the sanitizer builds') captures none in a lambda.
    const std::pair<const StrategyEntry&, Strategy&> looked = lookUp(strategyId);
    const StrategyEntry& entry = looked.first;
    Strategy& strategy = looked.second;
    RenderStats stats;
    stats.strategy = std::string(strategyId);
    stats.width = input.view.width;
    stats.height = input.view.height;
    stats.threads = options_.threads;

    if (options_.mode == ExecutionMode::Contended && !entry.contended)
        throw std::invalid_argument(kNoContendedMode);
    if (deep && !entry.deep) throw std::invalid_argument(kNoDeep);
    if (deep) {
        deep->pixels.assign(std::size_t(input.view.width) * std::size_t(input.view.height), {});
    }
    prepareFrame(input, *executor_, stats.timings, frame_, entry.drawOrder);
    stats.geometry = frame_.counters;
    frame_.geometry.lightGrid = nullptr;
    if (options_.lightGrid.culling != LightCulling::None && entry.lightGrid) {
        stats.lightGrid = cullLights(input);
        frame_.geometry.lightGrid = &lightGrid_;
    }
    FrameSettings settings = frameSettings(input.view.width, input.view.height);
    settings.background = background;
    settings.projection = projectionDepth(glm::dmat4(input.view.clipFromView));
    std::tie(settings.nearestDistance, settings.farthestDistance) =
        viewDistanceRange(frame_.geometry.triangles);
    settings.deep = deep;
    strategy.beginFrame(settings);
    {
        // Reported apart: a new image's first touch costs page faults that no stage owns.
        const auto t0 = std::chrono::steady_clock::now();
        image.resize(input.view.width, input.view.height);
        stats.imageAllocMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
    }
    const Executor* executor = executor_.get();
    // The tile scratch this frame uses, measured (raster/worker_scratch.h).
    WorkerScratch* scratches[] = {&executor_->scratch(), &inOrder_->scratch(), &contendedScratch_};
    for (WorkerScratch* s : scratches) s->beginFrame();
    TileProgress* const progress = options_.progress;
    for (;;) {
        if (progress) progress->plan(std::uint64_t(frame_.bins.grid.tileCount()));
        if (settings.mode == ExecutionMode::Contended)
            stats.raster = runTilesContended(
                frame_, settings.threads, contendedScratch_,
                [&](TileWork& work) { strategy.insertTile(work); },
                [&](TileWork& work) {
                    strategy.resolveTile(work, image);
                    if (progress) progress->tileDone();
                },
                stats.timings);
        else
            stats.raster = runTiles(
                frame_, *executor,
                [&](TileWork& work) {
                    strategy.renderTile(work, image);
                    if (progress) progress->tileDone();
                },
                stats.timings);
        const FrameEnd end = strategy.endFrame();
        if (end == FrameEnd::Done) break;
        if (++stats.passes > kMaxPasses)
            throw std::logic_error("a strategy asked for more than " + std::to_string(kMaxPasses) +
                                   " passes over one frame");
        if (end == FrameEnd::RenderAgainInTileOrder) executor = inOrder_.get();
    }
    stats.report = strategy.report();
    std::size_t scratchBytes = 0, largest = 0;
    for (const WorkerScratch* s : scratches) {
        scratchBytes += s->frameBytes();
        largest = std::max(largest, s->largestFrameBytes());
    }
    stats.strategyBufferBytes = strategy.bufferBytes() + scratchBytes;
    stats.bytesPerPixel = strategy.bytesPerPixel(largest);
    stats.totalMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

LightGridStats Renderer::cullLights(const FrameInput& input) {
    const auto t0 = std::chrono::steady_clock::now();
    buildLightGrid(lightGrid_, *input.lights, input.view, options_.lightGrid,
                   [this](std::size_t count, const std::function<void(std::size_t)>& body) {
                       executor_->parallelFor(count, body);
                   });
    LightGridStats s;
    s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    s.culling = options_.lightGrid.culling;
    s.cellSize = lightGrid_.cellSize();
    s.cellsX = lightGrid_.cellsX();
    s.cellsY = lightGrid_.cellsY();
    s.layers = lightGrid_.layers();
    s.slices = lightGrid_.slices();
    s.lights = input.lights->localCount();
    s.gridLights = lightGrid_.gridLights();
    double sum = 0, sliced = 0;
    for (int cy = 0; cy < s.cellsY; ++cy)
        for (int cx = 0; cx < s.cellsX; ++cx) {
            const double n = lightGrid_.lightsInCell(cx, cy);
            sum += n;
            s.maxLightsPerCell = std::max(s.maxLightsPerCell, n);
            for (int k = 0; k < s.slices; ++k) sliced += lightGrid_.lightsInSlice(cx, cy, k);
        }
    const double cells = double(s.cellsX) * double(s.cellsY);
    s.meanLightsPerCell = cells > 0 ? sum / cells : 0.0;
    s.meanLightsPerSlice = cells > 0 ? sliced / (cells * s.slices) : 0.0;
    return s;
}

std::pair<const StrategyEntry&, Strategy&> Renderer::lookUp(std::string_view id) {
    const StrategyEntry* entry = findStrategy(id);
    if (!entry) throw std::invalid_argument("unknown strategy '" + std::string(id) + "'");
    auto cached = strategies_.find(id);
    if (cached == strategies_.end())
        cached = strategies_.emplace(std::string(id), entry->create(options_.strategy)).first;
    return {*entry, *cached->second};
}

void Renderer::check(std::string_view strategyId, int width, int height) {
    const std::pair<const StrategyEntry&, Strategy&> looked = lookUp(strategyId);
    if (options_.mode == ExecutionMode::Contended && !looked.first.contended)
        throw std::invalid_argument(kNoContendedMode);
    looked.second.checkSettings(frameSettings(width, height));
}

FrameSettings Renderer::frameSettings(int width, int height) const {
    FrameSettings settings;
    settings.width = width;
    settings.height = height;
    settings.mode = options_.mode;
    settings.threads = options_.mode != ExecutionMode::Contended ? options_.threads
                       : options_.contendedThreads > 0           ? options_.contendedThreads
                                                                 : std::max(options_.threads, 1);
    return settings;
}

RenderResult render(const FrameInput& input, const glm::vec4& background,
                    std::string_view strategyId, const RenderOptions& options) {
    RenderResult r;
    r.stats = Renderer(options).render(input, background, strategyId, r.image);
    return r;
}

}  // namespace oitref
