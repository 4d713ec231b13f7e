// Frame input validation, prepareFrame's timed stages, and the tile loops: one task per tile, and
// the contended mode's insert shares and resolve on plain threads (pipeline.h).
#include "pipeline.h"

#include "executor.h"
#include "limits.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

namespace oitref {

namespace {

class StageTimer {
public:
    explicit StageTimer(double& ms) : ms_(ms), start_(std::chrono::steady_clock::now()) {}
    ~StageTimer() {
        ms_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
                   .count();
    }

private:
    double& ms_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace

void validateFrameInput(const FrameInput& input) {
    const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
    const int w = input.view.width, h = input.view.height;
    if (w < 1 || h < 1 || w > limits::kMaxViewport || h > limits::kMaxViewport)
        fail("viewport " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." +
             std::to_string(limits::kMaxViewport));
    if (!input.lights) fail("frame has no light set");
    std::uint64_t triangles = 0;
    for (std::size_t d = 0; d < input.draws.size(); ++d) {
        const Draw& draw = input.draws[d];
        const std::string where = "draw " + std::to_string(d);
        if (!draw.mesh) fail(where + " has no mesh");
        if (draw.materialIndex >= input.materials.size())
            fail(where + ": material index out of range");
        const Mesh& m = *draw.mesh;
        if (m.indices.size() % 3 != 0) fail(where + ": index count is not a multiple of 3");
        if (!m.normals.empty() && m.normals.size() != m.positions.size())
            fail(where + ": normal count differs from position count");
        if (!m.uvs.empty() && m.uvs.size() != m.positions.size())
            fail(where + ": uv count differs from position count");
        if (!m.uvs1.empty() && m.uvs1.size() != m.positions.size())
            fail(where + ": uvs1 count differs from position count");
        for (const std::uint32_t i : m.indices)
            if (i >= m.positions.size())
                fail(where + ": vertex index " + std::to_string(i) + " out of range");
        triangles += m.triangleCount();
    }
    // The clipper can split one triangle into up to seven.
    if (triangles * 7 > limits::kMaxTriangles)
        fail("frame has " + std::to_string(triangles) +
             " triangles, more than the pipeline's limit");
}

void prepareFrame(const FrameInput& input, const Executor& executor, PipelineTimings& timings,
                  PreparedFrame& frame, DrawOrder order) {
    validateFrameInput(input);
    frame.counters = {};
    {
        StageTimer t(timings.vertexMs);
        runVertexStage(input.draws, input.view, executor, frame.vertices);
    }
    {
        StageTimer t(timings.setupMs);
        runGeometryStage(input.draws, frame.vertices, input.materials, input.view.width,
                         input.view.height, executor, frame.chunks, frame.triangles,
                         frame.counters);
    }
    {
        StageTimer t(timings.sortMs);
        sortDrawOrder(order, input.draws, input.view, frame.triangles, frame.drawOrder);
    }
    {
        StageTimer t(timings.binMs);
        binTriangles(frame.triangles, TileGrid::forViewport(input.view.width, input.view.height),
                     frame.bins, frame.drawOrder);
    }
    frame.geometry.triangles = frame.triangles;
    frame.geometry.materials = input.materials;
    frame.geometry.lights = input.lights;
    frame.geometry.eye = input.view.eyeWorld();
}

RasterCounters runTiles(const PreparedFrame& frame, const Executor& executor,
                        const std::function<void(TileWork&)>& program, PipelineTimings& timings) {
    StageTimer t(timings.tilesMs);
    const TileGrid& grid = frame.bins.grid;
    std::vector<TileWork> work(grid.tileCount());
    executor.parallelFor(work.size(), [&](std::size_t i) {
        TileWork& w = work[i];
        w.tileIndex = static_cast<int>(i);
        w.rect = grid.rect(w.tileIndex);
        w.triangles = frame.bins.tile(w.tileIndex);
        w.frame = &frame.geometry;
        w.scratchSlot = &executor.scratchSlot();
        program(w);
        w.scratchSlot->endTile();
    });
    RasterCounters total;
    for (const TileWork& w : work) total += w.counters;
    return total;
}

RasterCounters runTilesContended(const PreparedFrame& frame, int threads, WorkerScratch& scratch,
                                 const std::function<void(TileWork&)>& insert,
                                 const std::function<void(TileWork&)>& resolve,
                                 PipelineTimings& timings) {
    if (!frame.drawOrder.empty())
        throw std::logic_error("the contended mode needs triangles in submission order");
    StageTimer t(timings.tilesMs);
    const TileGrid& grid = frame.bins.grid;
    const std::size_t tiles = std::size_t(grid.tileCount());
    const std::size_t shares = std::size_t(std::max(threads, 1));
    // Share k holds the triangles [k n / shares, (k + 1) n / shares) of the frame; every share
    // walks the tiles in the same order, so the threads meet in the same pixels.
    const std::size_t n = frame.triangles.size();
    std::vector<RasterCounters> shareCounters(shares);
    scratch.resize(shares);
    const auto insertShare = [&](std::size_t k) {
        const std::uint32_t first = std::uint32_t(k * n / shares);
        const std::uint32_t last = std::uint32_t((k + 1) * n / shares);
        for (std::size_t i = 0; i < tiles; ++i) {
            const std::span<const std::uint32_t> all = frame.bins.tile(int(i));
            const auto begin = std::lower_bound(all.begin(), all.end(), first);
            const auto end = std::lower_bound(begin, all.end(), last);
            TileWork w;
            w.tileIndex = int(i);
            w.rect = grid.rect(w.tileIndex);
            w.triangles = std::span<const std::uint32_t>(begin, end);
            w.frame = &frame.geometry;
            w.scratchSlot = &scratch.slot(k);
            insert(w);
            w.scratchSlot->endTile();
            shareCounters[k] += w.counters;
        }
    };
    const auto resolveShare = [&](std::size_t k) {
        for (std::size_t i = k; i < tiles; i += shares) {
            TileWork w;
            w.tileIndex = int(i);
            w.rect = grid.rect(w.tileIndex);
            w.frame = &frame.geometry;
            w.scratchSlot = &scratch.slot(k);
            resolve(w);
            w.scratchSlot->endTile();
        }
    };
    // Plain threads, started for the frame: each share really runs at the same time as the
    // others (a task scheduler may run them one after another), and ThreadSanitizer sees every
    // synchronisation (start and join).
    for (const auto& phase : {std::function<void(std::size_t)>(insertShare),
                              std::function<void(std::size_t)>(resolveShare)}) {
        std::vector<std::thread> workers;
        for (std::size_t k = 1; k < shares; ++k) workers.emplace_back(phase, k);
        phase(0);
        for (std::thread& w : workers) w.join();
    }
    RasterCounters total;
    for (const RasterCounters& c : shareCounters) total += c;
    return total;
}

}  // namespace oitref
