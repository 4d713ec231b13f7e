// The A-buffer family at 1024x1024 (issue 4): planes-N drawn back to front and front to back,
// every variant, 1 and 2 threads, in the tile-parallel mode. Each iteration renders one frame
// through Renderer::render, which keeps the strategy and its buffers from frame to frame.
// Counters: the strategy's own (stage 1 = gather/insert, stage 2 = sort, shade, blend),
// fragments/s over generated fragments.
#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include <benchmark/benchmark.h>

#include <string>

namespace oitref {
namespace {

const char* const kVariants[] = {"ppll-postsort", "ppll-postmerge16",  "presort-lf",
                                 "presort-lf*",   "presort-lf-merge2", "presort-lf-merge2*",
                                 "presort-cs",    "presort-cs*",       "blend-unsorted"};
const char* const kOrders[] = {"b2f", "f2b"};

void runFrames(benchmark::State& state, const Scene& scene, const char* strategy, int threads) {
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    Renderer renderer(RenderOptions{threads});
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
    for (const char* name : {"stored", "rejected_zcull", "rejected_saturation", "stage1_ms",
                             "stage2_ms", "steps_per_insertion", "max_list_length"})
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
    ->ArgsProduct({{0, 1, 2, 3, 4, 5, 6, 7, 8}, {16, 64}, {0, 1}, {1, 2}})
    ->ArgNames({"variant", "n", "order", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
