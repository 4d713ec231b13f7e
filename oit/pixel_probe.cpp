#include "pixel_probe.h"

#include "compositing.h"

#include "raster/executor.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace oitref {

namespace {

// Records the fragments of one pixel; no depth test, so every covered surface shows.
struct ProbeSink {
    int local;
    std::vector<ProbedFragment>& out;

    bool accepts(Opacity) const { return true; }
    bool test(int i, const DepthKey&) const { return i == local; }
    template <class F> bool write(int, const DepthKey& key, const F& f) {
        const ShadedFragment s = f.shaded();
        out.push_back({key, f.input.objectId, f.input.frontFacing, s.color, s.alpha});
        return true;
    }
};

}  // namespace

PixelProbe probePixel(const FrameInput& input, const glm::vec4& background, int x, int y) {
    if (x < 0 || y < 0 || x >= input.view.width || y >= input.view.height)
        throw std::invalid_argument("pixel " + std::to_string(x) + "," + std::to_string(y) +
                                    " is outside the " + std::to_string(input.view.width) + "x" +
                                    std::to_string(input.view.height) + " viewport");
    const Executor executor(0);
    PipelineTimings timings;
    PreparedFrame frame;
    prepareFrame(input, executor, timings, frame);
    const TileGrid& grid = frame.bins.grid;
    const int tile = (y / limits::kTileSize) * grid.tilesX + x / limits::kTileSize;
    TileWork work;
    work.tileIndex = tile;
    work.rect = grid.rect(tile);
    work.triangles = frame.bins.tile(tile);
    work.frame = &frame.geometry;

    PixelProbe probe;
    ProbeSink sink{(y - work.rect.y0) * limits::kTileSize + (x - work.rect.x0), probe.fragments};
    work.rasterize(sink);
    probe.discarded = work.counters.discarded;  // only this pixel passes the sink's test
    std::vector<ProbedFragment> sorted = probe.fragments;
    std::sort(sorted.begin(), sorted.end(), [](const ProbedFragment& a, const ProbedFragment& b) {
        return precedes(a.key, b.key);
    });
    glm::vec4 acc(0.0f);
    for (const ProbedFragment& f : sorted) {
        if (f.alpha >= 1.0f) {
            probe.nearestOpaque = f.key;
            acc = compositing::under(acc, glm::vec4(f.color, 1.0f));
            break;
        }
        acc = compositing::under(acc, ShadedFragment{f.color, f.alpha, false}.premultiplied());
        ++probe.transparentInFront;
    }
    probe.exact = compositing::under(acc, background);
    return probe;
}

}  // namespace oitref
