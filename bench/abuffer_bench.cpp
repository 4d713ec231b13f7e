// The A-buffer family at 1024x1024, in the tile-parallel mode. Each iteration renders one frame
// through Renderer::render, which keeps the strategy and its buffers from frame to frame.
//   BM_ABufferPlanes  planes-16/64, back to front and front to back, every variant and
//                     blend-unsorted for scale, 1 and 2 threads
//   BM_Table1         seed 000 Table 1 on the catalogue's stand-ins (alpha 0.5, saturation
//                     0.98): the Dragons (wide: ten bunnies), the Sponza atrium (engine: no
//                     atrium model is available, one view), the Hairball from outside and inside
//   BM_Figure10       seed 000 Fig. 10: planes-N, N = 1 ... 64, f2b and b2f, opacity 50 % and
//                     80 %, presort-lf* with saturation 0.99, 2 threads
// Counters: the strategy's own (stage 1 = gathering and sorting during insertion, stage 2 =
// sorting, shading and blending at resolve), fragments/s over generated fragments.
// bench/abuffer_report.py turns the JSON output into RESULTS.md's tables and Fig. 10's CSV and
// plot.
#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include <benchmark/benchmark.h>

#include <string>

namespace oitref {
namespace {

const char* const kVariants[] = {
    "ppll-postsort",      "ppll-postmerge16", "presort-lf",  "presort-lf*",    "presort-lf-merge2",
    "presort-lf-merge2*", "presort-cs",       "presort-cs*", "blend-unsorted", "presort-lf-bp"};
const char* const kOrders[] = {"b2f", "f2b"};

void runFrames(benchmark::State& state, const Scene& scene, const char* strategy, int threads,
               const StrategyOptions& options = {},
               ExecutionMode mode = ExecutionMode::TileParallel) {
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    Renderer renderer(RenderOptions{threads, mode, options});
    Image image;
    RenderStats last = renderer.render(in, scene.background, strategy, image);  // warm buffers
    for (auto _ : state) {
        last = renderer.render(in, scene.background, strategy, image);
        benchmark::DoNotOptimize(image.color.data());
    }
    const double frames = double(state.iterations());
    state.counters["fragments/s"] =
        benchmark::Counter(frames * double(last.raster.generated), benchmark::Counter::kIsRate);
    state.counters["fragments"] = double(last.raster.generated);
    for (const char* name :
         {"stored", "rejected_zcull", "rejected_saturation", "dropped_overflow", "stage1_ms",
          "stage2_ms", "steps_per_insertion", "max_list_length", "pool_bytes_frame", "cas_retries"})
        state.counters[name] = last.report.counter(name);
    state.SetLabel(std::string(strategy) + " threads=" + std::to_string(threads));
}

// args: variant index, planes N, order index, threads
void BM_ABufferPlanes(benchmark::State& state) {
    const Scene scene = loadScene("planes:n=" + std::to_string(state.range(1)) +
                                  ",order=" + kOrders[state.range(2)]);
    runFrames(state, scene, kVariants[state.range(0)], int(state.range(3)));
}
BENCHMARK(BM_ABufferPlanes)
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {16, 64}, {0, 1}, {1, 2}})
    ->ArgNames({"variant", "n", "order", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

const char* const kTable1Scenes[] = {"wide:alpha=0.5", "engine:alpha=0.5", "hairball:alpha=0.5",
                                     "hairball:alpha=0.5,eye=[0,0,0.3]"};

// args: variant index (the seven of seed 000), scene index, threads
void BM_Table1(benchmark::State& state) {
    const Scene scene = loadScene(kTable1Scenes[state.range(1)]);
    runFrames(state, scene, kVariants[state.range(0)], int(state.range(2)));
    state.SetLabel(std::string(kVariants[state.range(0)]) + " " + kTable1Scenes[state.range(1)] +
                   " threads=" + std::to_string(state.range(2)));
}
BENCHMARK(BM_Table1)
    ->ArgsProduct({{0, 1, 2, 3, 5, 6, 7}, {0, 1, 2, 3}, {1, 2}})
    ->ArgNames({"variant", "scene", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

const double kFigure10Alpha[] = {0.5, 0.8};

// args: order index, alpha index, N
void BM_Figure10(benchmark::State& state) {
    const Scene scene = loadScene("planes:n=" + std::to_string(state.range(2)) +
                                  ",alpha=" + std::to_string(kFigure10Alpha[state.range(1)]) +
                                  ",order=" + kOrders[state.range(0)]);
    const StrategyOptions options{{"saturation", "0.99"}};
    runFrames(state, scene, "presort-lf*", 2, options);
    state.SetLabel(std::string("presort-lf* ") + kOrders[state.range(0)] +
                   " alpha=" + std::to_string(kFigure10Alpha[state.range(1)]) +
                   " n=" + std::to_string(state.range(2)));
}
BENCHMARK(BM_Figure10)
    ->ArgsProduct({{0, 1}, {0, 1}, {1, 2, 4, 8, 12, 16, 24, 32, 48, 64}})
    ->ArgNames({"order", "alpha", "n"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The contended mode, where the insertion algorithms meet real races (atomics and locks): two
// threads split planes-16's triangles and insert into the same pixels. args: variant index,
// order index.
void BM_Contended(benchmark::State& state) {
    const Scene scene = loadScene(std::string("planes:n=16,order=") + kOrders[state.range(1)]);
    // The frame-wide pool, and every thread's share of a tile claims pages of its own: grow
    // (during the warm-up frame) rather than overflow.
    const StrategyOptions options{{"abuffer-grow", "true"}};
    runFrames(state, scene, kVariants[state.range(0)], 2, options, ExecutionMode::Contended);
    state.SetLabel(std::string(kVariants[state.range(0)]) + " contended " +
                   kOrders[state.range(1)]);
}
BENCHMARK(BM_Contended)
    ->ArgsProduct({{0, 2, 3, 6, 7}, {0, 1}})
    ->ArgNames({"variant", "order"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Seed 000 measured the A-buffer's cost when nothing is transparent: 0 % with the path removed
// (every material opaque: oitref then clears and walks no lists), 4 % with it present (a
// material whose alpha could vary, here a see-through lens of radius 0.5 pixel between pixel
// centres, so that every fragment is opaque). args: case (0 opaque materials, 1 lens of radius 0),
// strategy (0 opaque, 1 presort-lf), threads.
void BM_AllOpaque(benchmark::State& state) {
    const char* const scenes[] = {"engine:material=opaque",
                                  "engine:material=lens,lens_radius=0.5,lens_feather=0"};
    const char* const strategies[] = {"opaque", "presort-lf"};
    const Scene scene = loadScene(scenes[state.range(0)]);
    runFrames(state, scene, strategies[state.range(1)], int(state.range(2)));
    state.SetLabel(std::string(strategies[state.range(1)]) + " " + scenes[state.range(0)]);
}
BENCHMARK(BM_AllOpaque)
    ->ArgsProduct({{0, 1}, {0, 1}, {2}})
    ->ArgNames({"case", "strategy", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
