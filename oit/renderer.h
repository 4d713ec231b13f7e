// Renders one frame with one strategy: the raster pipeline's geometry stages, then the
// strategy as the tile program. This is the library's entry point for a render.
#pragma once

#include "registry.h"
#include "strategy.h"

#include "raster/image.h"
#include "raster/pipeline.h"
#include "shading/light_grid.h"

#include <map>
#include <memory>
#include <string>
#include <utility>

namespace oitref {

class TileProgress;  // raster/tile_progress.h

class Executor;

struct RenderOptions {
    RenderOptions() = default;
    RenderOptions(int threadCount, ExecutionMode executionMode = ExecutionMode::TileParallel,
                  const StrategyOptions& strategyOptions = {})
        : threads(threadCount), mode(executionMode), strategy(strategyOptions) {}

    int threads = 0;  // 0 = synchronous single-thread path; n >= 1 = a TBB arena of n threads
    ExecutionMode mode = ExecutionMode::TileParallel;
    // Contended mode: the threads that insert at once (0 = max(threads, 1)). Apart from
    // `threads` so that a test can run the geometry stages synchronously, without TBB, and
    // still insert from several threads (under ThreadSanitizer, which does not see the
    // synchronisation inside an uninstrumented TBB).
    int contendedThreads = 0;
    StrategyOptions strategy;  // for the strategies looked up by id
    // The light-culling pass (seed 000 §4.3): built before the tiles when culling is not None
    // and the strategy shades at resolve (StrategyEntry::lightGrid: the A-buffer family).
    LightGridSettings lightGrid;
    // Counts the tiles of every pass as they finish, for a progress display; nothing if null.
    TileProgress* progress = nullptr;
};

// What the light-culling pass built.
struct LightGridStats {
    LightCulling culling = LightCulling::None;
    int cellSize = 0, cellsX = 0, cellsY = 0, slices = 1, layers = 0;
    std::size_t lights = 0;                              // point and spot lights in the scene
    std::size_t gridLights = 0;                          // of them, those that can reach the view
    double meanLightsPerCell = 0, maxLightsPerCell = 0;  // in any slice of the cell
    double meanLightsPerSlice = 0;  // over every slice of every cell (= per cell in 2D)
    double ms = 0;
};

struct RenderStats {
    std::string strategy;
    int width = 0, height = 0;
    int threads = 0;
    GeometryCounters geometry;
    RasterCounters raster;
    PipelineTimings timings;
    LightGridStats lightGrid;
    double imageAllocMs = 0;  // allocating the image (zero when a reused image fits)
    double totalMs = 0;       // the whole render, stages and image allocation included
    // The strategy's frame-wide buffers and its tiles' scratch over every worker, measured.
    std::size_t strategyBufferBytes = 0;
    double bytesPerPixel = 0;  // Strategy::bytesPerPixel: what a GPU would need per pixel
    int passes = 1;  // times the tiles ran (a strategy may ask for another, Strategy::endFrame)
    StrategyReport report;  // the strategy's own counters and warnings
};

struct RenderResult {
    Image image;
    RenderStats stats;
};

// Renders frames with strategies, keeping the pipeline's memory and its worker threads from
// one render to the next: the way to render many frames or strategies. `background` is
// premultiplied linear RGBA. render() throws std::invalid_argument on bad input and writes
// every pixel of `image`, resizing it if needed.
class Renderer {
public:
    explicit Renderer(const RenderOptions& options);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // The strategy looked up in the registry by id, created with options.strategy on first
    // use and kept, with its buffers, for the next render. With `deep`, the strategy also
    // records every pixel's surfaces there (std::invalid_argument for a strategy that keeps no
    // per-pixel lists: StrategyEntry::deep).
    RenderStats render(const FrameInput& input, const glm::vec4& background,
                       std::string_view strategyId, Image& image, DeepFrame* deep = nullptr);

    // Throws std::invalid_argument when the strategy cannot render a width x height frame with
    // these options (unknown id, no contended mode, a budget too small), before any render:
    // creates and keeps the strategy, allocating none of its buffers.
    void check(std::string_view strategyId, int width, int height);

    // The light grid of the last render that built one. It refers to that render's LightSet:
    // valid while the frame's input lives.
    const LightGrid& lightGrid() const { return lightGrid_; }

private:
    // The settings of a width x height frame that check() and render() share: the size, the
    // mode, and the threads the tiles run with (the contended mode's own count in that mode).
    FrameSettings frameSettings(int width, int height) const;
    LightGridStats cullLights(const FrameInput& input);
    // The registry's row of the id and its strategy, created on first use, then kept.
    std::pair<const StrategyEntry&, Strategy&> lookUp(std::string_view id);

    RenderOptions options_;
    std::unique_ptr<Executor> executor_;
    std::unique_ptr<Executor> inOrder_;  // synchronous: tiles one after another, in order
    WorkerScratch contendedScratch_;     // the contended mode's shares' (one slot a share)
    PreparedFrame frame_;
    LightGrid lightGrid_;
    std::map<std::string, std::unique_ptr<Strategy>, std::less<>> strategies_;
};

// One render into a new image, with a Renderer of its own.
RenderResult render(const FrameInput& input, const glm::vec4& background,
                    std::string_view strategyId, const RenderOptions& options);

}  // namespace oitref
