// --debug-pixel's probe: the pixel's tile rasterized through a recording sink, its fragments
// sorted and composited front to back into the exact answer (pixel_probe.h).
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
    std::vector<int> order(probe.fragments.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        return precedes(probe.fragments[std::size_t(a)].key, probe.fragments[std::size_t(b)].key);
    });
    glm::vec4 acc(0.0f);
    for (const int i : order) {
        const ProbedFragment& f = probe.fragments[std::size_t(i)];
        const bool opaque = f.alpha >= 1.0f;
        acc = compositing::under(acc,
                                 opaque ? glm::vec4(f.color, 1.0f)
                                        : ShadedFragment{f.color, f.alpha, false}.premultiplied());
        probe.steps.push_back({i, acc});
        if (opaque) {
            probe.nearestOpaque = f.key;
            break;
        }
        ++probe.transparentInFront;
    }
    probe.exact = compositing::under(acc, background);
    probe.steps.push_back({-1, probe.exact});
    return probe;
}

}  // namespace oitref
