// Raster throughput at 1024x1024: triangles/s and fragments/s for large triangles (the planes
// scene: full-screen quads), small ones (a full-screen grid of 8-pixel triangles) and lit ones
// (planes in lit materials, the hairball), with the opaque and blend-unsorted strategies, on 1 and
// 2 threads. Each iteration renders one frame.
#include "grid_scene.h"

#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include <benchmark/benchmark.h>

#include <string>

namespace oitref {
namespace {

const char* const kStrategies[] = {"opaque", "blend-unsorted"};

void runFrame(benchmark::State& state, const Scene& scene, const char* strategy, int threads) {
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    RenderStats last;
    Renderer renderer(RenderOptions{threads});
    Image image;
    for (auto _ : state) {
        last = renderer.render(in, scene.background, strategy, image);
        benchmark::DoNotOptimize(image.color.data());
    }
    const double frames = double(state.iterations());
    state.counters["triangles/s"] =
        benchmark::Counter(frames * double(last.geometry.trianglesIn), benchmark::Counter::kIsRate);
    state.counters["fragments/s"] =
        benchmark::Counter(frames * double(last.raster.generated), benchmark::Counter::kIsRate);
    state.counters["fragments"] = double(last.raster.generated);
    state.counters["tiles_ms"] = last.timings.tilesMs;
    state.SetLabel(std::string(strategy) + " threads=" + std::to_string(threads));
}

// args: strategy index, planes N, threads
void BM_PlanesLargeTriangles(benchmark::State& state) {
    const Scene scene = loadScene("planes:n=" + std::to_string(state.range(1)) + ",order=b2f");
    runFrame(state, scene, kStrategies[state.range(0)], int(state.range(2)));
}
BENCHMARK(BM_PlanesLargeTriangles)
    ->ArgsProduct({{0, 1}, {16, 64}, {1, 2}})
    ->ArgNames({"strategy", "n", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// args: strategy index, threads
void BM_GridSmallTriangles(benchmark::State& state) {
    static const Scene scene = bench::smallTriangleScene();
    runFrame(state, scene, kStrategies[state.range(0)], int(state.range(1)));
}
BENCHMARK(BM_GridSmallTriangles)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"strategy", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Planes-16 (back to front) in a lit, two-sided material whose fragments read their interpolated
// attributes: model 0 Lambert, 1 physically based, under a directional light and two point lights.
Scene litPlanes(int model) {
    Scene scene = loadScene("planes:n=16,order=b2f");
    // Each plane has its own material, for its colour.
    for (Material& material : scene.materials) {
        const auto& plane = std::get<UnlitMaterial>(material);
        const auto lit = [&](auto m) {
            m.cull = CullMode::None;
            m.alpha = plane.alpha;
            m.color = plane.color;
            return Material(m);
        };
        material = model == 0 ? lit(LambertMaterial{}) : lit(PbrMaterial{});
    }
    scene.lights.directionals.push_back({{0.3f, -0.4f, -1.0f}, {1.0f, 1.0f, 1.0f}, 2.0f});
    scene.lights.points.push_back({{-0.5f, 0.5f, 1.0f}, {1.0f, 0.8f, 0.6f}, 1.0f, 0.0f});
    scene.lights.points.push_back({{0.5f, -0.5f, 1.0f}, {0.6f, 0.8f, 1.0f}, 1.0f, 4.0f});
    return scene;
}

// args: strategy index, material model (0 Lambert, 1 physically based), threads
void BM_LitPlanes(benchmark::State& state) {
    const Scene scene = litPlanes(int(state.range(1)));
    runFrame(state, scene, kStrategies[state.range(0)], int(state.range(2)));
}
BENCHMARK(BM_LitPlanes)
    ->ArgsProduct({{0, 1}, {0, 1}, {1, 2}})
    ->ArgNames({"strategy", "model", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The hairball (Lambert, 100+ layers of thin tubes in the middle), args: strategy index, threads
void BM_Hairball(benchmark::State& state) {
    static const Scene scene = loadScene("hairball");
    runFrame(state, scene, kStrategies[state.range(0)], int(state.range(1)));
}
BENCHMARK(BM_Hairball)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"strategy", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
