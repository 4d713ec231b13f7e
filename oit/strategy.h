// The interface every OIT strategy implements. A strategy is a tile program: for each screen
// tile it runs as many raster passes over the tile's triangles as it needs (an opaque pre-pass,
// K depth-peeling passes, one pass that builds per-pixel lists ...), then resolves the tile's
// pixels into the output image. The pipeline calls renderTile concurrently for different
// tiles, so it must only touch the given tile's pixels and its own per-tile scratch; inside a
// tile, triangles arrive in draw order (submission order unless the strategy's registry row
// declares another: StrategyEntry::drawOrder).
//
// Dispatch costs one virtual call per tile; the per-fragment work is a template instantiated
// for the strategy's sink (the contract: raster/fragment_sink.h).
#pragma once

#include "raster/counters.h"
#include "raster/image.h"
#include "raster/pipeline.h"
#include "raster/projection.h"
#include "strategy_options.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace oitref {

// How the tiles' raster work is spread over threads.
enum class ExecutionMode {
    // Each tile is rendered start to finish by one thread: deterministic, bit-identical for
    // every thread count.
    TileParallel,
    // The GPU's situation (seed 000 §5): every tile's triangles are split among all threads,
    // which insert into the same pixels at once, then the tiles resolve. Only strategies built
    // on atomics or locks support it (StrategyEntry::contended).
    Contended,
};

// Every pixel's composited surfaces, nearest first, as a strategy that keeps per-pixel lists
// (the A-buffer's) resolved them: `render --deep`. The last one of a pixel is its opaque surface
// (alpha 1) where it has one; the background is not among them.
struct DeepFragment {
    glm::vec4 premultiplied{0.0f};
    float depth = 0.0f;  // window depth
    std::uint32_t drawIndex = 0, primitiveIndex = 0, objectId = 0;
};
struct DeepFrame {
    std::vector<std::vector<DeepFragment>> pixels;  // row by row
};

struct FrameSettings {
    int width = 0, height = 0;
    glm::vec4 background{0.0f};  // premultiplied, behind everything
    int threads = 0;             // concurrency the tiles run with (0 = synchronous)
    ExecutionMode mode = ExecutionMode::TileParallel;
    // The camera's projection, and the view distances of the frame's nearest and farthest
    // set-up vertex (0 and 0 without triangles): the depth range of the scene in view, as an
    // engine takes it from the scene's bounds, for the strategies that warp depth (DepthWarp).
    ProjectionDepth projection;
    double nearestDistance = 0.0, farthestDistance = 0.0;
    // Where a strategy that records deep images (StrategyEntry::deep) puts each pixel's
    // surfaces; null: nowhere.
    DeepFrame* deep = nullptr;
};

// What a strategy says about its last frame beyond the pipeline's counters: named counters
// (the stats JSON's "strategy" object, in this order) and warnings for the user.
struct StrategyReport {
    std::vector<std::pair<std::string, double>> counters;
    std::vector<std::string> warnings;

    // Appends the named counters of a counter struct (raster/counters.h), in its table's order.
    template <class C> void append(const C& c) {
        forEachCounter(c, [&](const char* name, std::uint64_t value) {
            counters.emplace_back(name, double(value));
        });
    }
    // The counter's value; 0 when the strategy has no counter of that name.
    double counter(std::string_view name) const {
        for (const auto& [key, value] : counters)
            if (key == name) return value;
        return 0.0;
    }
};

// What the renderer does after the frame's tiles.
enum class FrameEnd {
    Done,
    RenderAgain,             // the strategy changed its buffers (grew): run the tiles again
    RenderAgainInTileOrder,  // run them again one after another in tile order: a result that
                             // depends on which tile came first (an overflowing pool) is then
                             // the same for every thread count
};

class Strategy {
public:
    virtual ~Strategy() = default;

    // Called once before the frame's tiles; a strategy with frame-wide buffers allocates here.
    virtual void beginFrame(const FrameSettings& settings) = 0;

    // Throws std::invalid_argument when the strategy cannot render a frame of these settings
    // with its options (an A-buffer budget too small for the resolution), allocating nothing:
    // the command line checks every selected strategy before the first render.
    virtual void checkSettings(const FrameSettings&) const {}

    // Renders and resolves one tile into `out`: it must write every pixel of work.rect (colour
    // and AOVs), since the image may hold the previous render.
    virtual void renderTile(TileWork& work, Image& out) const = 0;

    // Bytes of the strategy's own frame-wide buffers during the last frame (the A-buffer's
    // pool and heads). Its tiles' scratch, kept per worker (raster/worker_scratch.h), the
    // renderer measures: RenderStats::strategyBufferBytes is the sum.
    virtual std::size_t bufferBytes() const { return 0; }

    // The memory per pixel of the screen a GPU implementation of the last frame needs, in bytes:
    // the per-pixel buffers, plus, for the strategies that store fragments, their records
    // spread over the frame's pixels (the figure oit/README.md's table gives in formulas, and
    // bench/tradeoff.py plots errors against). `tileScratch`: the largest worker's tile scratch
    // in the last frame, measured, which holds the per-pixel buffers of the strategies that
    // keep a tile's state there.
    virtual double bytesPerPixel(std::size_t tileScratch) const = 0;

    // Called after every tile has rendered (or resolved).
    virtual FrameEnd endFrame() { return FrameEnd::Done; }
    virtual StrategyReport report() const { return {}; }

    // ExecutionMode::Contended, for a strategy whose row declares it (StrategyEntry::contended):
    // insertTile runs the geometry pass over `work.triangles` (a share of the tile's triangles)
    // concurrently with other threads' shares of the same tile; once all have finished,
    // resolveTile writes the tile's pixels.
    virtual void insertTile(TileWork& work) const;
    virtual void resolveTile(TileWork& work, Image& out) const;
};

}  // namespace oitref
