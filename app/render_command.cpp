// `oitref render` and `oitref reference` (render_command.h): the input checks, the loop over
// strategies and frames, each frame rendered by a strategy or by the reference into one
// FrameResult and written into staged output (EXR, PNG, stats JSON, deep EXR, light heat map),
// and summary.json over the run; every --debug-pixel printout is debug_pixel.cpp's.
#include "render_command.h"

#include "atomic_file.h"
#include "build_info.h"
#include "command_common.h"
#include "debug_pixel.h"
#include "deep_image.h"
#include "heat_map.h"
#include "image_io.h"
#include "printf.h"
#include "progress_bar.h"
#include "staged_output.h"
#include "stats_json.h"

#include "oit/pixel_probe.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <vector>

namespace oitref {

namespace {

namespace fs = std::filesystem;

// The lights of each pixel's light-grid cell, counted once per cell.
std::vector<float> lightsPerPixel(const LightGrid& grid, int width, int height) {
    const int size = grid.cellSize();
    std::vector<float> counts(std::size_t(width) * std::size_t(height));
    for (int cy = 0; cy < grid.cellsY(); ++cy)
        for (int cx = 0; cx < grid.cellsX(); ++cx) {
            const float n = float(grid.lightsInCell(cx, cy));
            for (int y = cy * size; y < std::min((cy + 1) * size, height); ++y)
                for (int x = cx * size; x < std::min((cx + 1) * size, width); ++x)
                    counts[std::size_t(y) * std::size_t(width) + std::size_t(x)] = n;
        }
    return counts;
}

// Triangles whose clip coordinates are not finite are dropped (the scene loader refuses what
// would produce them; a scene built in code may not): the frame is not what was asked for.
void warnNonFinite(const std::string& id, int frame, std::uint64_t dropped, std::ostream& err) {
    if (dropped > 0)
        err << id << " frame " << frame << ": warning: " << dropped
            << " triangles dropped: their clip coordinates are not finite (NaN or infinite "
               "vertices or transforms)\n";
}

// --debug-pixel names a pixel of the image.
void checkDebugPixel(const std::pair<int, int>& pixel, const Scene& scene) {
    const auto [x, y] = pixel;
    if (x < 0 || y < 0 || x >= scene.camera.width || y >= scene.camera.height)
        throw InputError(strprintf("--debug-pixel %d,%d is outside the %dx%d image", x, y,
                                   scene.camera.width, scene.camera.height));
}

// --deep writes the per-pixel lists that only the A-buffer strategies keep.
void checkDeepStrategies(const std::vector<std::string>& strategies) {
    for (const std::string& id : strategies)
        if (!findStrategy(id)->deep)
            throw InputError("--deep: " + id +
                             " keeps no per-pixel lists to write (the A-buffer strategies "
                             "do: ppll-*, presort-*)");
}

// Under --debug-pixel, each frame's probe of the pixel (the pipeline's fragments there and their
// exact composite), printed before the renders; each render's row shows its error against it.
std::vector<PixelProbe> probeDebugPixel(const RenderCommandOptions& o,
                                        const PreparedScene& prepared, int first, int frames,
                                        std::ostream& out) {
    const Scene& scene = prepared.scene;
    std::vector<PixelProbe> probes;
    if (o.debugPixel)
        for (int f = first; f < frames; ++f) {
            const auto [x, y] = *o.debugPixel;
            probes.push_back(probePixel(prepared.input(f), scene.background, x, y));
            printProbe(probes.back(), x, y, f, out);
        }
    return probes;
}

// What one frame's render gave, a strategy's or the reference's: one shape for both, so that
// the loop writes and prints every frame alike. The image itself stays in the caller's Image,
// which every render overwrites whole.
struct FrameResult {
    nlohmann::json stats;
    // The frame's channels beyond the image's own (output_channels.h).
    std::vector<std::uint8_t> edgeAmbiguous;
    std::vector<float> magnitude, lightCount;
    double ms = 0;
    std::uint64_t fragments = 0, stored = 0;
};

// What every frame of a run is rendered with and written to.
struct RenderRun {
    const RenderCommandOptions& o;
    const PreparedScene& prepared;
    Renderer& renderer;
    ProgressBar& bar;
    StagedOutput& output;
    std::ostream& out;
    std::ostream& err;
};

// Frame f by the Embree ground truth, with its deep EXR under --deep and its candidates at the
// debug pixel printed.
FrameResult renderReferenceFrame(const RenderRun& run, const std::string& id, int f,
                                 const RenderLabel& label, const std::string& stem, Image& image) {
    const RenderCommandOptions& o = run.o;
    const Scene& scene = run.prepared.scene;
    FrameResult result;
    std::optional<glm::ivec2> debug;
    if (o.debugPixel) debug = glm::ivec2(o.debugPixel->first, o.debugPixel->second);
    ReferenceOptions referenceOptions{o.threads, false, debug, o.deep};
    referenceOptions.progress = run.bar.tiles();
    ReferenceResult ref =
        renderReference(run.prepared.input(f), scene.background, referenceOptions);
    run.bar.end();
    if (debug) printDebugCandidates(ref.debugCandidates, run.out);
    if (o.deep)
        writeDeepExr(run.output.path(stem + ".deep.exr"),
                     referenceDeepImage(ref, run.prepared.draws, scene.background));
    image = std::move(ref.image);
    result.stats = referenceStatsJson(label, ref.stats);
    warnNonFinite(id, f, ref.stats.nonFinite, run.err);
    result.edgeAmbiguous = std::move(ref.edgeAmbiguous);
    result.magnitude = std::move(ref.magnitude);
    result.ms = ref.stats.totalMs;
    result.fragments = ref.stats.candidates;
    result.stored = ref.stats.surfaces;
    return result;
}

// Frame f by strategy `id`, with its deep EXR under --deep, its warnings, and the light heat map
// when the light-culling pass ran.
FrameResult renderStrategyFrame(const RenderRun& run, const std::string& id, int f,
                                const RenderLabel& label, const std::string& stem, Image& image) {
    const RenderCommandOptions& o = run.o;
    const Scene& scene = run.prepared.scene;
    FrameResult result;
    RenderStats r;
    DeepFrame deep;
    try {
        r = run.renderer.render(run.prepared.input(f), scene.background, id, image,
                                o.deep ? &deep : nullptr);
        run.bar.end();
    } catch (const std::invalid_argument& e) {
        throw InputError(id + ": " + e.what());
    }
    if (o.deep)
        writeDeepExr(run.output.path(stem + ".deep.exr"),
                     deepImageOf(deep, image.width, image.height, scene.background));
    result.stats = statsJson(label, r);
    for (const std::string& w : r.report.warnings)
        run.err << id << " frame " << f << ": warning: " << w << "\n";
    warnNonFinite(id, f, r.geometry.nonFinite, run.err);
    if (r.lightGrid.culling != LightCulling::None) {
        result.lightCount = lightsPerPixel(run.renderer.lightGrid(), image.width, image.height);
        writeHeatMapPng(run.output.path(stem + ".lights.png"), image.width, image.height,
                        result.lightCount, std::max(float(r.lightGrid.maxLightsPerCell), 1.0f));
    }
    result.ms = r.totalMs;
    result.fragments = r.raster.generated;
    result.stored = r.raster.stored;
    return result;
}

// The files of every frame: the EXR of its channels, the PNG of its image, its stats JSON.
void writeFrameFiles(StagedOutput& output, const std::string& stem, const FrameChannels& channels,
                     const nlohmann::json& stats) {
    writeExr(output.path(stem + ".exr"), channels);
    writePng(output.path(stem + ".png"), channels.image);
    writeTextFile(output.path(stem + ".json"), stats.dump(2) + "\n");
}

}  // namespace

int runRender(const RenderCommandOptions& o, std::ostream& out, std::ostream& err) {
    const PreparedScene prepared(
        loadCommandScene(o.scene, err, "oitref: warning: "), o.scene,
        {.width = o.width, .height = o.height, .count = o.frames, .allFrames = true});
    const Scene& scene = prepared.scene;
    const std::vector<std::string> strategies =
        o.reference ? std::vector<std::string>{"reference"} : selectStrategies(o.strategy);
    const int first = prepared.first, frames = prepared.end;  // render takes frames from 0

    if (o.debugPixel) checkDebugPixel(*o.debugPixel, scene);

    std::optional<StagedOutput> staged;
    openStagedOutput(staged, o.out);
    StagedOutput& output = *staged;
    nlohmann::json summary = {
        {"scene", o.scene}, {"build", buildJson()}, {"renders", nlohmann::json::array()}};
    const int total = int(strategies.size()) * frames;
    RenderOptions renderOptions{o.threads, o.mode, o.strategyOptions};
    renderOptions.lightGrid = o.lightGrid;
    ProgressBar bar(err, o.progress, total);
    renderOptions.progress = bar.tiles();
    Renderer renderer(renderOptions);
    if (!o.reference) checkStrategies(renderer, strategies, scene);
    if (o.deep && !o.reference) checkDeepStrategies(strategies);
    Image image;  // reused: every render overwrites all of it
    const std::vector<PixelProbe> probes = probeDebugPixel(o, prepared, first, frames, out);
    out << strprintf("%-20s %6s %10s %14s %14s\n", "strategy", "frame", "ms", "fragments",
                     "stored");

    const RenderRun run{o, prepared, renderer, bar, output, out, err};
    int done = 0;
    for (const std::string& id : strategies) {
        for (int f = first; f < frames; ++f) {
            bar.begin(strprintf("%s frame %d", id.c_str(), f));
            const RenderLabel label{o.scene, f, scene.frameCount()};
            const std::string stem = frameFileStem(id, f, scene.frameCount());
            const FrameResult r = o.reference ? renderReferenceFrame(run, id, f, label, stem, image)
                                              : renderStrategyFrame(run, id, f, label, stem, image);
            const FrameChannels channels{image, r.edgeAmbiguous, r.magnitude, r.lightCount};
            writeFrameFiles(output, stem, channels, r.stats);
            summary["renders"].push_back(r.stats);
            out << strprintf("%-20s %6d %10.2f %14llu %14llu", id.c_str(), f, r.ms,
                             (unsigned long long)r.fragments, (unsigned long long)r.stored);
            if (o.debugPixel)
                printPixelValues(channels, o.debugPixel->first, o.debugPixel->second,
                                 probes[std::size_t(f)], out);
            out << "\n";
            ++done;
        }
    }

    writeTextFile(output.path("summary.json"), summary.dump(2) + "\n");
    output.commit();
    out << strprintf("wrote %d render(s) of %s to %s\n", done, o.scene.c_str(),
                     output.destination().c_str());
    out.flush();
    if (!out) throw std::runtime_error("cannot write the report to standard output");
    return 0;
}

}  // namespace oitref
