#include "stats_json.h"

namespace oitref {

nlohmann::json buildJson() {
    return {
        {"version", OITREF_VERSION}, {"build_type", OITREF_BUILD_TYPE}, {"compiler", __VERSION__}};
}

nlohmann::json statsJson(const RenderLabel& label, const RenderStats& s) {
    const GeometryCounters& g = s.geometry;
    const RasterCounters& r = s.raster;
    return {
        {"scene", label.scene},
        {"strategy", s.strategy},
        {"frame", label.frame},
        {"frame_count", label.frameCount},
        {"resolution", {s.width, s.height}},
        {"threads", s.threads},
        {"triangles",
         {{"in", g.trianglesIn},
          {"clipped", g.clipped},
          {"culled", g.culled},
          {"degenerate", g.degenerate},
          {"outside_viewport", g.outsideViewport},
          {"non_finite", g.nonFinite},
          {"set_up", g.emitted}}},
        {"fragments",
         {{"generated", r.generated},
          {"depth_tested", r.depthTested},
          {"passed", r.depthPassed},
          {"discarded", r.discarded},
          {"stored", r.stored}}},
        {"ms",
         {{"vertex", s.timings.vertexMs},
          {"setup", s.timings.setupMs},
          {"binning", s.timings.binMs},
          {"tiles", s.timings.tilesMs},
          {"image_alloc", s.imageAllocMs},
          {"total", s.totalMs}}},
        {"strategy_buffer_bytes", s.strategyBufferBytes},
        {"build", buildJson()},
    };
}

}  // namespace oitref
