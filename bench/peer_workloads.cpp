// oitref's side of the llvmpipe peer benchmark (bench/compare_llvmpipe.sh): renders planes or the
// small-triangle grid at 1024x1024 with one strategy, prints each frame's time, and the stages'
// times and the strategy's counters of the last frame, as one JSON line, and writes the last
// frame as an EXR, the command line of bench/peers/llvmpipe's llvmpipe_peer, so that a script
// runs the two alike.
#include "grid_scene.h"

#include "app/image_io.h"
#include "oit/renderer.h"
#include "raster/simd_target.h"
#include "scenes/scene_loader.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace oitref {
namespace {

int run(int argc, char** argv) {
    CLI::App app{"oitref's side of the llvmpipe peer benchmark"};
    std::string sceneName = "planes", order = "b2f", strategy, image;
    int n = 16, threads = 2, frames = 5, warmup = 2;
    std::vector<std::string> optionTexts;
    app.add_option("--scene", sceneName, "planes or grid")
        ->check(CLI::IsMember({"planes", "grid"}));
    app.add_option("--n", n, "planes: quads")->check(CLI::Range(1, 1 << 16));
    app.add_option("--order", order, "planes: b2f or f2b")->check(CLI::IsMember({"b2f", "f2b"}));
    app.add_option("--strategy", strategy, "strategy id")->required();
    app.add_option("--option", optionTexts, "NAME=VALUE, a strategy option (repeatable)");
    app.add_option("--threads", threads, "worker threads")->check(CLI::Range(0, 1024));
    app.add_option("--frames", frames, "timed frames")->check(CLI::Range(1, 1 << 20));
    app.add_option("--warmup", warmup, "untimed frames first")->check(CLI::Range(0, 1 << 20));
    app.add_option("--image", image, "write the last frame here (EXR)");
    std::string simd;
    app.add_option("--simd", simd, "SIMD target of the row kernels (default: the best)")
        ->check(CLI::IsMember(simdTargets()));
    CLI11_PARSE(app, argc, argv);
    useSimdTarget(simd);

    StrategyOptions options;
    for (const std::string& text : optionTexts) {
        const std::size_t eq = text.find('=');
        if (eq == std::string::npos) throw std::invalid_argument("--option takes NAME=VALUE");
        options.set(text.substr(0, eq), text.substr(eq + 1));
    }
    const Scene scene = sceneName == "grid"
                            ? bench::smallTriangleScene()
                            : loadScene("planes:n=" + std::to_string(n) + ",order=" + order);
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    Renderer renderer(RenderOptions{threads, ExecutionMode::TileParallel, options});
    Image result;
    RenderStats last;
    std::vector<double> ms;
    for (int f = 0; f < warmup + frames; ++f) {
        const auto start = std::chrono::steady_clock::now();
        last = renderer.render(in, scene.background, strategy, result);
        const auto end = std::chrono::steady_clock::now();
        if (f >= warmup)
            ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
    if (!image.empty()) writeExr(image, FrameChannels{result});
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    std::printf("{\"peer\": \"oitref\", \"scene\": \"%s\", \"n\": %d, \"order\": \"%s\", "
                "\"strategy\": \"%s\", \"simd\": \"%s\", \"threads\": %d, \"fragments\": %llu, "
                "\"triangles\": %llu, "
                "\"stages_ms\": {\"vertex\": %.3f, \"setup\": %.3f, \"sort\": %.3f, \"bin\": %.3f, "
                "\"tiles\": %.3f}, \"ms\": [",
                sceneName.c_str(), n, order.c_str(), strategy.c_str(), simdTarget().c_str(),
                threads, static_cast<unsigned long long>(last.raster.generated),
                static_cast<unsigned long long>(last.geometry.trianglesIn), last.timings.vertexMs,
                last.timings.setupMs, last.timings.sortMs, last.timings.binMs,
                last.timings.tilesMs);
    for (std::size_t i = 0; i < ms.size(); ++i) std::printf("%s%.3f", i ? ", " : "", ms[i]);
    std::printf("], \"median_ms\": %.3f, \"report\": {", sorted[sorted.size() / 2]);
    for (std::size_t i = 0; i < last.report.counters.size(); ++i) {
        const auto& [name, value] = last.report.counters[i];
        // JSON has no NaN or infinity.
        if (std::isfinite(value))
            std::printf("%s\"%s\": %.17g", i ? ", " : "", name.c_str(), value);
        else
            std::printf("%s\"%s\": null", i ? ", " : "", name.c_str());
    }
    std::printf("}}\n");
    return 0;
}

}  // namespace
}  // namespace oitref

int main(int argc, char** argv) {
    try {
        return oitref::run(argc, argv);
    } catch (const std::exception& e) {
        std::cerr << "peer_workloads: " << e.what() << "\n";
        return 2;
    }
}
