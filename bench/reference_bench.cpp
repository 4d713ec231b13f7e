// Ground-truth throughput at 1024x1024: rays/s and candidates/s on planes-64, the hairball and the
// engine, on 1 and 2 threads. Each iteration renders one whole reference frame.
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include <benchmark/benchmark.h>

namespace oitref {
namespace {

const char* const kScenes[] = {"planes:n=64", "hairball", "engine"};

// args: scene index, threads
void BM_Reference(benchmark::State& state) {
    Scene scene = loadScene(kScenes[state.range(0)]);
    scene.setResolution(1024, 1024);
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    ReferenceStats last;
    for (auto _ : state) {
        const ReferenceResult r =
            renderReference(in, scene.background, {int(state.range(1)), false, std::nullopt});
        benchmark::DoNotOptimize(r.image.color.data());
        last = r.stats;
    }
    const double frames = double(state.iterations());
    state.counters["rays/s"] =
        benchmark::Counter(frames * double(last.pixels), benchmark::Counter::kIsRate);
    state.counters["candidates/s"] =
        benchmark::Counter(frames * double(last.candidates), benchmark::Counter::kIsRate);
    state.counters["candidates"] = double(last.candidates);
    state.counters["surfaces"] = double(last.surfaces);
    state.counters["trace_ms"] = last.traceMs;
    state.counters["build_ms"] = last.buildMs;
    state.SetLabel(std::string(kScenes[state.range(0)]) +
                   " threads=" + std::to_string(state.range(1)));
}
BENCHMARK(BM_Reference)
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->ArgNames({"scene", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
