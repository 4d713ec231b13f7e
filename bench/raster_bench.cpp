// Raster throughput at 1024x1024: triangles/s and fragments/s for large triangles (the planes
// scene: full-screen quads) and small ones (a full-screen grid of 8-pixel triangles), with the
// opaque and blend-unsorted strategies, on 1 and 2 threads. Each iteration renders one frame.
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

// A full-screen grid of 4x4-pixel cells split in two: 131072 triangles of 8 pixels each.
Scene smallTriangleScene() {
    constexpr int kSize = 1024, kCell = 4, kCells = kSize / kCell;
    Scene s;
    s.name = "grid-small";
    s.camera.explicitMatrices = true;  // identity: positions are NDC
    s.camera.width = s.camera.height = kSize;
    Mesh& m = s.meshes.emplace_back();
    for (int j = 0; j <= kCells; ++j)
        for (int i = 0; i <= kCells; ++i)
            m.positions.push_back(
                {2.0f * float(i) / kCells - 1.0f, 2.0f * float(j) / kCells - 1.0f, 0.0f});
    for (std::uint32_t j = 0; j < kCells; ++j)
        for (std::uint32_t i = 0; i < kCells; ++i) {
            const std::uint32_t a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 1, d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    UnlitMaterial mat;
    mat.alpha.value = 0.5f;
    s.materials.push_back(mat);
    s.objects.push_back({"grid", 0, 0, glm::mat4(1.0f), 0});
    return s;
}

// args: strategy index, threads
void BM_GridSmallTriangles(benchmark::State& state) {
    static const Scene scene = smallTriangleScene();
    runFrame(state, scene, kStrategies[state.range(0)], int(state.range(1)));
}
BENCHMARK(BM_GridSmallTriangles)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"strategy", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
