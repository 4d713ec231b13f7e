// The light-culling pass (seed 000 §4.3-4.4) on many-lights at 1024x768, presort-lf, 2 threads:
//   BM_LightCulling  lights 1 ... 1024 x culling none / raster / analytic: the grid's build
//                    time, the shade-compositing pass (stage 2) and the frame, and the lights
//                    per cell. Without a grid, shading cost follows the lights in the scene;
//                    with one, the lights that reach each cell.
//   BM_LightCellSize cell sizes 8 ... 64 at 256 lights, both builders.
//   BM_LightSlices   depth-aware culling: 0 (2D), 8, 16, 32 depth slices per 16 px cell, at 256
//                    and 1024 lights, the raster builder.
// Each iteration renders one frame through Renderer::render (the grid is rebuilt per frame).
#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include <benchmark/benchmark.h>

#include <string>

namespace oitref {
namespace {

const LightCulling kCullings[] = {LightCulling::None, LightCulling::Raster, LightCulling::Analytic};

void runFrames(benchmark::State& state, int lights, LightCulling culling, int cellSize,
               int slices = 0) {
    const Scene scene = loadScene("many-lights:lights=" + std::to_string(lights));
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    RenderOptions options{2};
    options.lightGrid = {culling, cellSize, slices};
    Renderer renderer(options);
    Image image;
    RenderStats last = renderer.render(in, scene.background, "presort-lf", image);
    double cullingMs = 0, stage2 = 0;
    for (auto _ : state) {
        last = renderer.render(in, scene.background, "presort-lf", image);
        cullingMs += last.lightGrid.ms;
        stage2 += last.report.counter("stage2_ms");
        benchmark::DoNotOptimize(image.color.data());
    }
    const double frames = double(state.iterations());
    state.counters["light_culling_ms"] = cullingMs / frames;
    state.counters["stage2_ms"] = stage2 / frames;
    state.counters["stage1_ms"] = last.report.counter("stage1_ms");
    state.counters["lights_per_cell"] =
        culling == LightCulling::None ? double(lights) : last.lightGrid.meanLightsPerCell;
    state.counters["max_lights_per_cell"] =
        culling == LightCulling::None ? double(lights) : last.lightGrid.maxLightsPerCell;
    state.counters["grid_lights"] = double(last.lightGrid.gridLights);
    state.counters["lights_per_slice"] =
        culling == LightCulling::None ? double(lights) : last.lightGrid.meanLightsPerSlice;
    state.counters["composited"] = last.report.counter("composited");
    state.SetLabel(std::string(lightCullingName(culling)) + " lights=" + std::to_string(lights) +
                   " cell=" + std::to_string(cellSize) + " slices=" + std::to_string(slices));
}

// args: lights, culling index
void BM_LightCulling(benchmark::State& state) {
    runFrames(state, int(state.range(0)), kCullings[state.range(1)], 16);
}
BENCHMARK(BM_LightCulling)
    ->ArgsProduct({{1, 4, 16, 64, 256, 1024}, {0, 1, 2}})
    ->ArgNames({"lights", "culling"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// args: cell size, culling index
void BM_LightCellSize(benchmark::State& state) {
    runFrames(state, 256, kCullings[state.range(1)], int(state.range(0)));
}
BENCHMARK(BM_LightCellSize)
    ->ArgsProduct({{8, 16, 32, 64}, {1, 2}})
    ->ArgNames({"cell", "culling"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// args: lights, slices
void BM_LightSlices(benchmark::State& state) {
    runFrames(state, int(state.range(0)), LightCulling::Raster, 16, int(state.range(1)));
}
BENCHMARK(BM_LightSlices)
    ->ArgsProduct({{256, 1024}, {0, 8, 16, 32}})
    ->ArgNames({"lights", "slices"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
