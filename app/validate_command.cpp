#include "validate_command.h"

#include "compare_command.h"
#include "image_io.h"
#include "printf.h"
#include "render_command.h"
#include "staged_output.h"

#include "oit/registry.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace oitref {

namespace {

// The temporal-stability table: every strategy on frames 0 ... frames-1 of the camera path,
// its mean abs error per frame, and the largest and mean change of that error between
// consecutive frames. True when an exact strategy failed on some frame.
bool validateFrames(const Scene& scene, const std::vector<Draw>& draws, int frames,
                    const std::vector<std::string>& ids, Renderer& renderer,
                    const ValidateCommandOptions& o, std::ostream& out) {
    std::vector<std::vector<double>> errors(ids.size());
    std::vector<std::string> failures(ids.size());  // "frame f at x,y" of an exact strategy
    bool failed = false;
    Image image;
    for (int f = 0; f < frames; ++f) {
        const FrameInput input = frameInput(scene, f, draws);
        const ReferenceResult reference =
            renderReference(input, scene.background, {o.threads, false, std::nullopt});
        std::optional<ReferenceResult> opaqueReference;
        for (std::size_t s = 0; s < ids.size(); ++s) {
            const StrategyEntry& entry = *findStrategy(ids[s]);
            if (entry.ignoresAlpha && !opaqueReference)
                opaqueReference =
                    renderReference(input, scene.background, {o.threads, true, std::nullopt});
            const ReferenceResult& truth = entry.ignoresAlpha ? *opaqueReference : reference;
            renderer.render(input, scene.background, ids[s], image);
            const ImageComparison c =
                compareImages(image, truth.image, o.tolerance, truth.edgeAmbiguous);
            errors[s].push_back(c.meanAbs);
            const bool exact =
                o.exact || toleranceClass(entry, o.strategyOptions) == ToleranceClass::Exact;
            if (exact && c.pixelsOverTolerance > 0) {
                failed = true;
                failures[s] +=
                    strprintf(" frame %d at %d,%d;", f, c.worstCountedX, c.worstCountedY);
            }
        }
    }
    out << strprintf("temporal stability over %d frames (mean abs error per frame; popping = its "
                     "change from one frame to the next):\n",
                     frames);
    out << strprintf("%-20s %12s %12s  %s\n", "strategy", "popping max", "popping mean",
                     "mean abs per frame");
    for (std::size_t s = 0; s < ids.size(); ++s) {
        double most = 0, sum = 0;
        std::string perFrame;
        for (int f = 0; f < frames; ++f) {
            perFrame += strprintf(" %.3e", errors[s][std::size_t(f)]);
            if (f == 0) continue;
            const double change =
                std::abs(errors[s][std::size_t(f)] - errors[s][std::size_t(f) - 1]);
            most = std::max(most, change);
            sum += change;
        }
        out << strprintf("%-20s %12.3e %12.3e %s\n", ids[s].c_str(), most, sum / (frames - 1),
                         perFrame.c_str());
        if (!failures[s].empty())
            out << strprintf("  %s FAIL (over %.1e off edge-ambiguous pixels):%s reproduce with "
                             "oitref render --scene '%s' --strategy %s --width %d --height %d "
                             "--frames F+1 --debug-pixel x,y (and the strategy options used "
                             "here)\n",
                             ids[s].c_str(), o.tolerance, failures[s].c_str(), o.scene.c_str(),
                             ids[s].c_str(), scene.camera.width, scene.camera.height);
    }
    return failed;
}

}  // namespace

int runValidate(const ValidateCommandOptions& o, std::ostream& out) {
    Scene scene = loadScene(o.scene);
    applyResolution(o.width, o.height, scene);
    const std::vector<std::string> ids = selectStrategies(o.strategy);
    const std::vector<Draw> draws = scene.draws();
    if (o.frames && (*o.frames < 1 || *o.frames > scene.frameCount()))
        throw InputError(strprintf("--frames %d is outside 1..%d (the scene's frames)", *o.frames,
                                   scene.frameCount()));
    const int frames = o.frames.value_or(1);
    const FrameInput input = frameInput(scene, 0, draws);
    try {
        validateFrameInput(input);
    } catch (const std::invalid_argument& e) {
        throw InputError(o.scene + ": " + e.what());
    }
    std::optional<StagedOutput> staged;
    if (o.out) {
        try {
            staged.emplace(*o.out);
        } catch (const std::invalid_argument& e) {
            throw InputError(std::string("--out: ") + e.what());
        }
    }
    const auto path = [&](const std::string& name) -> std::optional<std::filesystem::path> {
        if (!staged) return std::nullopt;
        return staged->path(name);
    };

    // The ground truth, and its all-opaque variant for strategies that ignore alpha.
    const ReferenceResult reference =
        renderReference(input, scene.background, {o.threads, false, std::nullopt});
    std::optional<ReferenceResult> opaqueReference;
    out << strprintf("scene %s, %dx%d, %d threads: reference %.2f ms, %llu edge-ambiguous pixels\n",
                     o.scene.c_str(), scene.camera.width, scene.camera.height, o.threads,
                     reference.stats.totalMs,
                     (unsigned long long)reference.stats.edgeAmbiguousPixels);
    out << strprintf("%-20s %-11s %10s %10s %10s %7s %9s %9s %9s %7s  %s\n", "strategy", "class",
                     "max abs", "mean abs", "RMSE", "PSNR", "% >1/255", "over tol", "ms", "x ref",
                     "result");
    RenderOptions renderOptions{o.threads, o.mode, o.strategyOptions};
    renderOptions.lightGrid = o.lightGrid;
    Renderer renderer(renderOptions);
    Image image;
    bool failed = false;
    for (const std::string& id : ids) {
        const StrategyEntry& entry = *findStrategy(id);
        if (entry.ignoresAlpha && !opaqueReference)
            opaqueReference =
                renderReference(input, scene.background, {o.threads, true, std::nullopt});
        const ReferenceResult& truth = entry.ignoresAlpha ? *opaqueReference : reference;
        RenderStats stats;
        try {
            stats = renderer.render(input, scene.background, id, image);
        } catch (const std::invalid_argument& e) {
            throw InputError(id + ": " + e.what());
        }
        for (const std::string& w : stats.report.warnings)
            out << strprintf("  %s: warning: %s\n", id.c_str(), w.c_str());
        const ImageComparison c =
            compareImages(image, truth.image, o.tolerance, truth.edgeAmbiguous,
                          path(strategyFileStem(id) + ".error.png"));
        const bool exact =
            o.exact || toleranceClass(entry, o.strategyOptions) == ToleranceClass::Exact;
        const bool fail = exact && c.pixelsOverTolerance > 0;
        failed |= fail;
        out << strprintf("%-20s %-11s %10.3e %10.3e %10.3e %7.2f %9.4g %9llu %9.2f %7.2f  %s\n",
                         id.c_str(), exact ? "exact" : "approximate", c.maxAbs, c.meanAbs, c.rmse,
                         c.psnr, 100.0 * c.shareOver8Bit, (unsigned long long)c.pixelsOverTolerance,
                         stats.totalMs, stats.totalMs / truth.stats.totalMs,
                         fail    ? "FAIL"
                         : exact ? "pass"
                                 : "reported");
        if (fail)
            out << strprintf(
                "  worst pixel %d,%d; reproduce: oitref render --scene '%s' --strategy "
                "%s --width %d --height %d --debug-pixel %d,%d (and the strategy options used "
                "here)\n",
                c.worstCountedX, c.worstCountedY, o.scene.c_str(), id.c_str(), scene.camera.width,
                scene.camera.height, c.worstCountedX, c.worstCountedY);
        if (staged) writeExr(staged->path(strategyFileStem(id) + ".exr"), image);
    }
    if (frames > 1) failed |= validateFrames(scene, draws, frames, ids, renderer, o, out);
    if (staged) {
        writeExr(staged->path("reference.exr"), reference.image, reference.edgeAmbiguous);
        // Depth complexity: transparent surfaces in front of the first opaque one (seed 000
        // Fig. 9, seed 001 Fig. 4.2d).
        std::vector<float> layers(reference.image.transparentCount.begin(),
                                  reference.image.transparentCount.end());
        const float most = layers.empty() ? 0.0f : *std::max_element(layers.begin(), layers.end());
        writeHeatMapPng(staged->path("depth-complexity.png"), scene.camera.width,
                        scene.camera.height, layers, most);
        staged->commit();
        out << strprintf("heat maps (inferno, black 0 to yellow = maximum) in %s; depth complexity "
                         "up to %.0f layers\n",
                         staged->destination().c_str(), double(most));
    }
    return failed ? 3 : 0;
}

}  // namespace oitref
