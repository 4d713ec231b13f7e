// The fields of a strategy's and of the reference's stats JSON (stats_json.h); the build facts
// they record are build_info.cpp's.
#include "stats_json.h"

#include "build_info.h"

namespace oitref {

namespace {

template <class C> nlohmann::json countersJson(const C& counters) {
    nlohmann::json j = nlohmann::json::object();
    forEachCounter(counters, [&](const char* name, std::uint64_t value) { j[name] = value; });
    return j;
}

}  // namespace

nlohmann::json statsJson(const RenderLabel& label, const RenderStats& s) {
    nlohmann::json own = nlohmann::json::object();
    for (const auto& [name, value] : s.report.counters) own[name] = value;
    return {
        {"scene", label.scene},
        {"strategy", s.strategy},
        {"frame", label.frame},
        {"frame_count", label.frameCount},
        {"resolution", {s.width, s.height}},
        {"threads", s.threads},
        {"triangles", countersJson(s.geometry)},
        {"fragments", countersJson(s.raster)},
        {"ms",
         {{"vertex", s.timings.vertexMs},
          {"setup", s.timings.setupMs},
          {"draw_order_sort", s.timings.sortMs},
          {"binning", s.timings.binMs},
          {"tiles", s.timings.tilesMs},
          {"light_culling", s.lightGrid.ms},
          {"image_alloc", s.imageAllocMs},
          {"total", s.totalMs}}},
        {"light_grid",
         {{"culling", std::string(lightCullingName(s.lightGrid.culling))},
          {"cell_size", s.lightGrid.cellSize},
          {"cells", {s.lightGrid.cellsX, s.lightGrid.cellsY}},
          {"slices", s.lightGrid.slices},
          {"layers", s.lightGrid.layers},
          {"lights", s.lightGrid.lights},
          {"grid_lights", s.lightGrid.gridLights},
          {"mean_lights_per_cell", s.lightGrid.meanLightsPerCell},
          {"max_lights_per_cell", s.lightGrid.maxLightsPerCell},
          {"mean_lights_per_slice", s.lightGrid.meanLightsPerSlice}}},
        {"strategy_buffer_bytes", s.strategyBufferBytes},
        {"bytes_per_pixel", s.bytesPerPixel},
        {"passes", s.passes},
        {"strategy_counters", own},
        {"warnings", s.report.warnings},
        {"build", buildJson()},
    };
}

nlohmann::json referenceStatsJson(const RenderLabel& label, const ReferenceStats& s) {
    const double seconds = s.traceMs / 1000.0;
    return {
        {"scene", label.scene},
        {"strategy", "reference"},
        {"frame", label.frame},
        {"frame_count", label.frameCount},
        {"resolution", {s.width, s.height}},
        {"threads", s.threads},
        {"triangles", s.triangles},
        {"non_finite_triangles", s.nonFinite},
        {"covers",
         {{"inflated", s.coversInflated}, {"strip", s.coversStrip}, {"box", s.coversBox}}},
        {"pixels", s.pixels},
        {"candidates",
         {{"tested", s.candidates},
          {"owned", s.owned},
          {"not_owned", s.notOwned},
          {"discarded", s.discarded},
          {"duplicates", s.duplicates}}},
        {"surfaces", s.surfaces},
        {"edge_ambiguous_pixels", s.edgeAmbiguousPixels},
        {"embree_version", s.embreeVersion},
        {"candidates_per_s", seconds > 0 ? double(s.candidates) / seconds : 0.0},
        {"ms",
         {{"build", s.buildMs}, {"trace", s.traceMs}, {"mask", s.maskMs}, {"total", s.totalMs}}},
        {"build", buildJson()},
    };
}

}  // namespace oitref
