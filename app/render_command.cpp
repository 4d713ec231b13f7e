// The render/reference loop over strategies and frames into staged output (EXR, PNG, stats JSON,
// light heat maps, summary.json) and its input checks (render_command.h); --debug-pixel's
// printouts are debug_pixel.cpp's.
#include "render_command.h"

#include "command_common.h"
#include "debug_pixel.h"
#include "deep_image.h"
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

}  // namespace

int runRender(const RenderCommandOptions& o, std::ostream& out, std::ostream& err) {
    const PreparedScene prepared(
        loadCommandScene(o.scene, err, "oitref: warning: "), o.scene,
        {.width = o.width, .height = o.height, .count = o.frames, .allFrames = true});
    const Scene& scene = prepared.scene;
    const std::vector<std::string> strategies =
        o.reference ? std::vector<std::string>{"reference"} : selectStrategies(o.strategy);
    const int first = prepared.first, frames = prepared.end;  // render takes frames from 0

    if (o.debugPixel) {
        const auto [x, y] = *o.debugPixel;
        if (x < 0 || y < 0 || x >= scene.camera.width || y >= scene.camera.height)
            throw InputError(strprintf("--debug-pixel %d,%d is outside the %dx%d image", x, y,
                                       scene.camera.width, scene.camera.height));
    }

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
    if (o.deep && !o.reference)
        for (const std::string& id : strategies)
            if (!findStrategy(id)->deep)
                throw InputError("--deep: " + id +
                                 " keeps no per-pixel lists to write (the A-buffer strategies "
                                 "do: ppll-*, presort-*)");
    Image image;  // reused: every render overwrites all of it
    std::vector<PixelProbe> probes;
    if (o.debugPixel)
        for (int f = first; f < frames; ++f) {
            const auto [x, y] = *o.debugPixel;
            probes.push_back(probePixel(prepared.input(f), scene.background, x, y));
            printProbe(probes.back(), x, y, f, out);
        }
    out << strprintf("%-20s %6s %10s %14s %14s\n", "strategy", "frame", "ms", "fragments",
                     "stored");
    int done = 0;
    for (const std::string& id : strategies) {
        for (int f = first; f < frames; ++f) {
            bar.begin(strprintf("%s frame %d", id.c_str(), f));
            const RenderLabel label{o.scene, f, scene.frameCount()};
            const std::string stem = frameFileStem(id, f, scene.frameCount());
            nlohmann::json stats;
            // The frame's channels beyond the image's own (output_channels.h).
            std::vector<std::uint8_t> edgeAmbiguous;
            std::vector<float> magnitude, lightCount;
            double ms = 0;
            std::uint64_t fragments = 0, stored = 0;
            if (o.reference) {
                std::optional<glm::ivec2> debug;
                if (o.debugPixel) debug = glm::ivec2(o.debugPixel->first, o.debugPixel->second);
                ReferenceOptions referenceOptions{o.threads, false, debug, o.deep};
                referenceOptions.progress = bar.tiles();
                ReferenceResult ref =
                    renderReference(prepared.input(f), scene.background, referenceOptions);
                bar.end();
                if (debug) printDebugCandidates(ref.debugCandidates, out);
                if (o.deep)
                    writeDeepExr(output.path(stem + ".deep.exr"),
                                 referenceDeepImage(ref, prepared.draws, scene.background));
                image = std::move(ref.image);
                stats = referenceStatsJson(label, ref.stats);
                warnNonFinite(id, f, ref.stats.nonFinite, err);
                edgeAmbiguous = std::move(ref.edgeAmbiguous);
                magnitude = std::move(ref.magnitude);
                ms = ref.stats.totalMs;
                fragments = ref.stats.candidates;
                stored = ref.stats.surfaces;
            } else {
                RenderStats r;
                DeepFrame deep;
                try {
                    r = renderer.render(prepared.input(f), scene.background, id, image,
                                        o.deep ? &deep : nullptr);
                    bar.end();
                } catch (const std::invalid_argument& e) {
                    throw InputError(id + ": " + e.what());
                }
                if (o.deep)
                    writeDeepExr(output.path(stem + ".deep.exr"),
                                 deepImageOf(deep, image.width, image.height, scene.background));
                stats = statsJson(label, r);
                for (const std::string& w : r.report.warnings)
                    err << id << " frame " << f << ": warning: " << w << "\n";
                warnNonFinite(id, f, r.geometry.nonFinite, err);
                if (r.lightGrid.culling != LightCulling::None) {
                    lightCount = lightsPerPixel(renderer.lightGrid(), image.width, image.height);
                    writeHeatMapPng(output.path(stem + ".lights.png"), image.width, image.height,
                                    lightCount,
                                    std::max(float(r.lightGrid.maxLightsPerCell), 1.0f));
                }
                ms = r.totalMs;
                fragments = r.raster.generated;
                stored = r.raster.stored;
            }
            const FrameChannels channels{image, edgeAmbiguous, magnitude, lightCount};
            writeExr(output.path(stem + ".exr"), channels);
            writePng(output.path(stem + ".png"), image);
            writeTextFile(output.path(stem + ".json"), stats.dump(2) + "\n");
            summary["renders"].push_back(stats);
            out << strprintf("%-20s %6d %10.2f %14llu %14llu", id.c_str(), f, ms,
                             (unsigned long long)fragments, (unsigned long long)stored);
            if (o.debugPixel) {
                const glm::vec4 c = image.at(o.debugPixel->first, o.debugPixel->second);
                const glm::vec4 d = glm::abs(c - probes[std::size_t(f)].exact);
                out << strprintf("   pixel (%.6f, %.6f, %.6f, %.6f), max error %.2e", double(c.r),
                                 double(c.g), double(c.b), double(c.a),
                                 double(std::max({d.r, d.g, d.b, d.a})));
                const std::size_t i = image.index(o.debugPixel->first, o.debugPixel->second);
                const std::vector<const OutputChannel*> present = channelsOf(channels);
                for (std::size_t k = 4; k < present.size(); ++k)  // the AOVs after R, G, B, A
                    out << strprintf(", %s %g", std::string(present[k]->name).c_str(),
                                     double(present[k]->value(channels, i)));
            }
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
