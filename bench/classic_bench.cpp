// The classic strategies (seed 001, seed 002) at the scenes' sizes, tile-parallel mode. Each
// iteration renders one frame through Renderer::render, which keeps the strategy's buffers.
//   BM_Table51    seed 002 Table 5.1: wide, deep, deep-occluded x none (opaque), additive,
//                 delayed (blend-unsorted), depth sorted (sorted-object-zwrite),
//                 multiplicative, depth peeling with 1 ... 10 passes; 2 threads
//   BM_Planes     planes-16 / planes-64 at 1024x1024: blend-unsorted, wboit, 16-pass peel,
//                 dual-peel of 16 layers, 1 and 2 threads (against llvmpipe's figures)
//   BM_Figure47   seed 001 Fig. 4.7: the per-pixel linked list (ppll-postsort) on planes-N,
//                 one more full-screen quad per step, N = 1 ... 32; 2 threads
//   BM_Figure46   seed 001 Fig. 4.6: the frames of particles-approach (the camera comes closer
//                 to the smoke) with sorted-object, wboit and ppll-postsort; counter
//                 fragments_per_pixel = fragments stored per pixel of the frame; 2 threads
// Counters: generated and shaded fragments (depth_passed: those that passed the early test
// and ran the material), the strategy's pass counts. bench/classic_report.py writes the tables.
#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include <benchmark/benchmark.h>

#include <string>

namespace oitref {
namespace {

void runFrames(benchmark::State& state, const Scene& scene, int frame, const char* strategy,
               int threads, const StrategyOptions& options = {}) {
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, frame, draws);
    Renderer renderer(RenderOptions{threads, ExecutionMode::TileParallel, options});
    Image image;
    RenderStats last = renderer.render(in, scene.background, strategy, image);  // warm buffers
    for (auto _ : state) {
        last = renderer.render(in, scene.background, strategy, image);
        benchmark::DoNotOptimize(image.color.data());
    }
    const double pixels = double(scene.camera.width) * double(scene.camera.height);
    state.counters["fragments"] = double(last.raster.generated);
    state.counters["depth_passed"] = double(last.raster.depthPassed);
    state.counters["stored"] = double(last.raster.stored);
    state.counters["fragments_per_pixel"] = double(last.raster.stored) / pixels;
    state.counters["transparent_passes"] = last.report.counter("transparent_passes_frame");
    state.counters["sort_ms"] = last.timings.sortMs;
    state.SetLabel(std::string(strategy) + " threads=" + std::to_string(threads));
}

const char* const kTable51Scenes[] = {"wide", "deep", "deep-occluded"};
const char* const kTable51Modes[] = {"opaque", "additive", "blend-unsorted", "sorted-object-zwrite",
                                     "multiplicative"};

// args: scene, mode (0-4: kTable51Modes; 5 + k: depth peeling with k + 1 passes)
void BM_Table51(benchmark::State& state) {
    const Scene scene = loadScene(kTable51Scenes[state.range(0)]);
    const int mode = int(state.range(1));
    StrategyOptions options;
    if (mode >= 5) options.set("peel-layers", std::to_string(mode - 4));
    runFrames(state, scene, 0, mode < 5 ? kTable51Modes[mode] : "peel", 2, options);
    state.SetLabel(
        std::string(kTable51Scenes[state.range(0)]) + " " +
        (mode < 5 ? std::string(kTable51Modes[mode]) : "peel(" + std::to_string(mode - 4) + ")"));
}
BENCHMARK(BM_Table51)
    ->ArgsProduct({{0, 1, 2}, benchmark::CreateDenseRange(0, 14, 1)})
    ->ArgNames({"scene", "mode"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

const char* const kPlanesStrategies[] = {"blend-unsorted", "wboit", "peel", "dual-peel"};

// args: strategy, planes N, threads
void BM_Planes(benchmark::State& state) {
    const Scene scene = loadScene("planes:n=" + std::to_string(state.range(1)));
    const StrategyOptions options{{"peel-layers", "16"}};
    runFrames(state, scene, 0, kPlanesStrategies[state.range(0)], int(state.range(2)), options);
}
BENCHMARK(BM_Planes)
    ->ArgsProduct({{0, 1, 2, 3}, {16, 64}, {1, 2}})
    ->ArgNames({"strategy", "n", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// args: planes N
void BM_Figure47(benchmark::State& state) {
    const Scene scene = loadScene("planes:n=" + std::to_string(state.range(0)));
    runFrames(state, scene, 0, "ppll-postsort", 2);
}
BENCHMARK(BM_Figure47)
    ->DenseRange(1, 32, 1)
    ->ArgName("n")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

const char* const kFigure46Strategies[] = {"sorted-object", "wboit", "ppll-postsort"};

// args: strategy, frame
void BM_Figure46(benchmark::State& state) {
    const Scene scene = loadScene("particles-approach");
    runFrames(state, scene, int(state.range(1)), kFigure46Strategies[state.range(0)], 2);
}
BENCHMARK(BM_Figure46)
    ->ArgsProduct({{0, 1, 2}, benchmark::CreateDenseRange(0, 9, 1)})
    ->ArgNames({"strategy", "frame"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
