// The frame driver of the raster pipeline: vertex stage -> primitive assembly, clipping and
// setup -> binning, then the tiles, each handed to a tile program (an OIT strategy) that
// rasterizes the tile's triangles as often as it needs and writes the tile's final pixels.
#pragma once

#include "binner.h"
#include "draw_order.h"
#include "geometry_stage.h"
#include "mesh.h"
#include "tile_rasterizer.h"
#include "worker_scratch.h"

#include "shading/lights.h"
#include "shading/material.h"

#include <cassert>
#include <functional>
#include <span>
#include <vector>

namespace oitref {

class Executor;

struct FrameInput {
    View view;
    std::span<const Draw> draws;
    std::span<const Material> materials;
    const LightSet* lights = nullptr;
};

// Throws std::invalid_argument naming the first problem: a viewport outside
// [1, limits::kMaxViewport], a draw without mesh, an index or material out of range.
void validateFrameInput(const FrameInput& input);

struct PipelineTimings {
    double vertexMs = 0, setupMs = 0, sortMs = 0, binMs = 0, tilesMs = 0;
};

// The geometry of one frame, set up and binned: what every tile reads. Keep one from frame to
// frame: prepareFrame reuses its memory, since fresh pages cost a page fault each, and that
// was most of the time of a frame of small triangles.
struct PreparedFrame {
    std::vector<SetupTriangle> triangles;
    std::vector<std::uint32_t> drawOrder;  // the triangles in draw order; empty = submission
    BinnedTriangles bins;
    GeometryCounters counters;
    FrameGeometry geometry;  // views into `triangles` and the input's materials and lights

    // Working memory of the stages.
    std::vector<std::vector<ClipVertex>> vertices;
    std::vector<GeometryChunk> chunks;
};

// Runs the geometry stages of `input` into `frame`, binning the triangles in `order`.
void prepareFrame(const FrameInput& input, const Executor& executor, PipelineTimings& timings,
                  PreparedFrame& frame, DrawOrder order = DrawOrder::Submission);

// One tile's work, as a tile program sees it.
struct TileWork {
    int tileIndex = 0;
    TileRect rect;
    std::span<const std::uint32_t> triangles;  // draw order (submission order unless sorted)
    const FrameGeometry* frame = nullptr;
    RasterCounters counters;
    ScratchSlot* scratchSlot = nullptr;  // the worker's (raster/worker_scratch.h)

    // One raster pass over the tile's triangles into `sink` (its contract: fragment_sink.h).
    template <class Sink> void rasterize(Sink& sink) {
        rasterizeTile(*frame, triangles, rect, sink, counters);
    }
    // The worker's buffer of type T, kept from tile to tile (its contents are the last tile's).
    template <class T> T& scratch() {
        assert(scratchSlot && "TileWork::scratch without a worker's slot (runTiles sets it)");
        return scratchSlot->get<T>();
    }
};

// Runs `program` on every tile (concurrently unless the executor is synchronous) and sums the
// tiles' counters in tile order.
RasterCounters runTiles(const PreparedFrame& frame, const Executor& executor,
                        const std::function<void(TileWork&)>& program, PipelineTimings& timings);

// The contended mode (triangles in submission order only): the frame's triangles are split into
// `threads` runs, one thread each; every thread calls insert() on each tile with its run's
// triangles of that tile, concurrently with the others. Once all have finished, resolve() runs once
// per tile (work.triangles empty), the tiles spread over the threads. Share k works with
// `scratch`'s slot k.
RasterCounters runTilesContended(const PreparedFrame& frame, int threads, WorkerScratch& scratch,
                                 const std::function<void(TileWork&)>& insert,
                                 const std::function<void(TileWork&)>& resolve,
                                 PipelineTimings& timings);

}  // namespace oitref
