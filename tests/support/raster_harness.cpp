// Coverage counting through a recording sink, identity views and one-draw frames for raster tests
// (raster_harness.h).
#include "raster_harness.h"

#include "raster/limits.h"

namespace oitref::test {

namespace {

struct CountingSink {
    CoverageResult& result;
    bool accepts(Opacity) const { return true; }
    bool test(int, const DepthKey&) const { return true; }
    template <class F> bool write(int, const DepthKey&, const F& f) {
        const FragmentInput& in = f.input;
        const std::size_t i = std::size_t(in.pixel.y) * result.width + in.pixel.x;
        ++result.count[i];
        result.last[i] = in;
        return true;
    }
};

}  // namespace

CoverageResult rasterizeCoverage(const FrameInput& input, int threads) {
    CoverageResult r;
    r.width = input.view.width;
    r.height = input.view.height;
    r.count.assign(std::size_t(r.width) * r.height, 0);
    r.last.assign(r.count.size(), FragmentInput{});
    const Executor executor(threads);
    PipelineTimings timings;
    PreparedFrame frame;
    prepareFrame(input, executor, timings, frame);
    r.geometry = frame.counters;
    r.raster = runTiles(
        frame, executor,
        [&](TileWork& work) {
            CountingSink sink{r};
            work.rasterize(sink);
        },
        timings);
    return r;
}

View identityView(int width, int height) {
    View v;
    v.width = width;
    v.height = height;
    return v;
}

glm::vec3 ndcFromWindow(const View& view, double x, double y, double z) {
    return {float(2.0 * x / view.width - 1.0), float(1.0 - 2.0 * y / view.height), float(z)};
}

FrameInput SimpleFrame::input() const {
    draws = {Draw{&mesh, glm::mat4(1.0f), 0, 0}};
    FrameInput in;
    in.view = view;
    in.draws = draws;
    in.materials = materials;
    in.lights = &lights;
    return in;
}

SimpleFrame simpleFrame(const View& view, std::vector<glm::vec3> positions,
                        std::vector<std::uint32_t> indices, CullMode cull) {
    SimpleFrame f;
    f.view = view;
    f.mesh.positions = std::move(positions);
    f.mesh.indices = std::move(indices);
    UnlitMaterial m;
    m.cull = cull;
    f.materials.push_back(m);
    return f;
}

}  // namespace oitref::test
