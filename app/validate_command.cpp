// `oitref validate` (validate_command.h): the ground truth, each strategy's render, their
// figures, and each strategy's verdict by its tolerance class.
#include "validate_command.h"

#include "deep_image.h"
#include "image_io.h"
#include "printf.h"
#include "render_command.h"
#include "staged_output.h"
#include "verdict.h"

#include "oit/registry.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

namespace oitref {

namespace {

Guarantee guaranteeFor(const StrategyEntry& entry, const ValidateCommandOptions& o) {
    return o.exact ? Guarantee{ToleranceClass::Exact} : guaranteeOf(entry, o.strategyOptions);
}

// The ground truth a strategy is compared with: the composited one, or the all-opaque one for
// a strategy that ignores alpha. Rendered once each, when first needed.
class Truths {
public:
    // `recordSurfaces`: the composited truth keeps every pixel's surfaces (deep images).
    Truths(const FrameInput& input, const glm::vec4& background, int threads,
           bool recordSurfaces = false)
        : input_(input), background_(background), threads_(threads),
          recordSurfaces_(recordSurfaces) {}
    const ReferenceResult& of(const StrategyEntry& entry) { return get(entry.ignoresAlpha); }
    const ReferenceResult& composited() { return get(false); }

private:
    const ReferenceResult& get(bool allOpaque) {
        std::optional<ReferenceResult>& r = allOpaque ? opaque_ : composited_;
        if (!r) {
            ReferenceOptions options;
            options.threads = threads_;
            options.allOpaque = allOpaque;
            options.recordSurfaces = recordSurfaces_ && !allOpaque;
            r = renderReference(input_, background_, options);
        }
        return *r;
    }

    FrameInput input_;
    glm::vec4 background_;
    int threads_;
    bool recordSurfaces_;
    std::optional<ReferenceResult> composited_, opaque_;
};

// The temporal-stability table: every strategy on frames 0 ... frames-1 of the camera path,
// its mean abs error per frame, and the largest and mean change of that error between
// consecutive frames. True when a strategy broke its guarantee on some frame.
bool validateFrames(const Scene& scene, const std::vector<Draw>& draws, int frames,
                    const std::vector<std::string>& ids, Renderer& renderer,
                    const ValidateCommandOptions& o, std::ostream& out) {
    std::vector<std::vector<double>> errors(ids.size());
    std::vector<std::string> failures(ids.size());  // "frame f at x,y" of a judged strategy
    bool failed = false;
    Image image;
    for (int f = 0; f < frames; ++f) {
        Truths truths(frameInput(scene, f, draws), scene.background, o.threads);
        for (std::size_t s = 0; s < ids.size(); ++s) {
            const StrategyEntry& entry = *findStrategy(ids[s]);
            const ReferenceResult& truth = truths.of(entry);
            renderer.render(frameInput(scene, f, draws), scene.background, ids[s], image);
            errors[s].push_back(compareImages(image, truth.image, 1.0 / 255.0).meanAbs);
            const Verdict v = judge(image, truth, guaranteeFor(entry, o), {o.strict, o.tolerance});
            if (!v.pass) {
                failed = true;
                failures[s] += strprintf(" frame %d at %d,%d;", f, v.worstX, v.worstY);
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
            out << strprintf("  %s FAIL (over its bound):%s reproduce with oitref render --scene "
                             "'%s' --strategy %s --width %d --height %d --frames F+1 "
                             "--debug-pixel x,y%s\n",
                             ids[s].c_str(), failures[s].c_str(), o.scene.c_str(), ids[s].c_str(),
                             scene.camera.width, scene.camera.height,
                             o.strategyOptions.commandLine(findStrategy(ids[s])->options).c_str());
    }
    return failed;
}

// What the verdict line says beyond pass or fail, for the classes that have more to say.
void printClassDetails(const std::string& id, const Verdict& v, const ValidateCommandOptions& o,
                       std::ostream& out) {
    const Guarantee& g = v.guarantee;
    if (g.kind == ToleranceClass::ExactWithinLayers && v.beyond > 0)
        out << strprintf("  %s: %llu pixels deeper than its %d-fragment array, max abs %.3e "
                         "there (%s)\n",
                         id.c_str(), (unsigned long long)v.beyond, g.layers, v.beyondMaxAbs,
                         o.strict ? "judged: --strict" : "reported apart; --strict judges them");
    if (g.kind == ToleranceClass::Bounded)
        out << strprintf("  %s: bound (1 - %.4g) C per pixel plus rounding; the worst pixel "
                         "(%d,%d) is at %.3g of it\n",
                         id.c_str(), g.saturation, v.worstX, v.worstY, v.worstRatio);
}

// An image made elsewhere: flat, or deep with its exact composite as the flat image.
struct OutsideImage {
    ForeignImage flat;
    std::optional<DeepImage> deep;
};

OutsideImage readOutsideImage(const std::filesystem::path& file, const ForeignImageOptions& input) {
    if (!isDeepImage(file)) return {readForeignImage(file, input), std::nullopt};
    OutsideImage o{{}, readDeepExr(file)};
    const Image flat = compositeDeep(*o.deep);
    o.flat.file = file;
    o.flat.width = flat.width;
    o.flat.height = flat.height;
    o.flat.value = o.flat.low = o.flat.high = flat.color;
    o.flat.encoding = strprintf("deep, %zu samples, composited exactly", o.deep->samples.size());
    return o;
}

// One row of the table for an image made elsewhere (validate --image); true when it passes.
bool validateImage(const OutsideImage& outside, const Scene& scene, const std::vector<Draw>& draws,
                   const ReferenceResult& reference, const ValidateCommandOptions& o,
                   const std::optional<std::filesystem::path>& heatMap, std::ostream& out) {
    const ForeignImage& image = outside.flat;
    const CompareThresholds& t = o.imageThresholds;
    ImageComparison c = compareImages(image, reference.image, t, reference.edgeAmbiguous, heatMap);
    std::optional<DeepListComparison> lists;
    std::optional<DeepImage> truthLists;  // the truth's surfaces, for a deep image
    if (outside.deep) {
        truthLists = referenceDeepImage(reference, draws, scene.background);
        lists = compareDeepLists(*outside.deep, *truthLists, reference.edgeAmbiguous);
        const double judged = double(reference.image.color.size() - c.excluded);
        c.pass = c.pass && 100.0 * double(lists->pixelsDiffering) <= t.failPercent * judged;
    }
    const std::string name = image.file.filename().string();
    out << strprintf("%-20s %-11s %10.3e %10.3e %10.3e %7.2f %9.4g %10llu %9s %7s %8s  %s\n",
                     name.c_str(), "image", c.maxAbs, c.meanAbs, c.rmse, c.psnr,
                     100.0 * c.shareOver8Bit, (unsigned long long)c.pixelsOverTolerance, "-", "-",
                     "-", c.pass ? "pass" : "FAIL");
    out << strprintf("  %s: %s; %s over %.3e counted (at most %g %% may be), %llu edge-ambiguous "
                     "pixels excluded (%llu of them over)\n",
                     name.c_str(), image.encoding.c_str(),
                     c.channels == 4 ? "pixels with a channel" : "pixels with a colour channel",
                     t.fail, t.failPercent, (unsigned long long)c.excluded,
                     (unsigned long long)c.excludedOver);
    if (c.quantized)
        out << strprintf("  %s: errors within the step of a stored code count 0 (decoded values' "
                         "max abs %.3e)\n",
                         name.c_str(), c.rawMaxAbs);
    if (lists) {
        const char* matching = lists->matching == DeepListComparison::Matching::DrawAndPrimitive
                                   ? "matched by drawIndex and primitiveId"
                               : lists->matching == DeepListComparison::Matching::ObjectAndPrimitive
                                   ? "matched by objectId and primitiveId"
                                   : "no id channels: only counted";
        out << strprintf("  %s: surfaces (%s): %llu pixels whose lists differ from the truth's "
                         "(%llu missing, %llu extra, %llu misordered), %llu more edge-ambiguous\n",
                         name.c_str(), matching, (unsigned long long)lists->pixelsDiffering,
                         (unsigned long long)lists->missing, (unsigned long long)lists->extra,
                         (unsigned long long)lists->misordered,
                         (unsigned long long)lists->excludedDiffering);
        if (lists->firstX >= 0)
            out << strprintf("  first such pixel %d,%d: both lists with validate ... --debug-pixel "
                             "%d,%d\n",
                             lists->firstX, lists->firstY, lists->firstX, lists->firstY);
    }
    if (outside.deep && o.debugPixel) {
        const std::size_t i = reference.image.index(o.debugPixel->first, o.debugPixel->second);
        out << strprintf("  %s at %d,%d:\n%s  the truth's surfaces there:\n%s", name.c_str(),
                         o.debugPixel->first, o.debugPixel->second,
                         describeDeepPixel(*outside.deep, i).c_str(),
                         describeDeepPixel(*truthLists, i).c_str());
    }
    if (!c.pass && c.worstCountedX >= 0)
        out << strprintf("  worst counted pixel %d,%d; its surfaces and exact composite: oitref "
                         "reference --scene '%s' --width %d --height %d --debug-pixel %d,%d\n",
                         c.worstCountedX, c.worstCountedY, o.scene.c_str(), scene.camera.width,
                         scene.camera.height, c.worstCountedX, c.worstCountedY);
    return c.pass;
}

}  // namespace

int runValidate(const ValidateCommandOptions& o, std::ostream& out) {
    if (o.tolerance && !(std::isfinite(*o.tolerance) && *o.tolerance >= 0))
        throw InputError(strprintf("--tolerance %g: expected a finite number >= 0", *o.tolerance));
    Scene scene = loadScene(o.scene);
    for (const std::string& w : scene.warnings) out << "warning: " << w << "\n";
    // The images are read and checked before anything is rendered; the scene renders at the
    // size of the first unless --width or --height says otherwise.
    std::vector<OutsideImage> images;
    bool anyDeep = false;
    for (const std::filesystem::path& file : o.images) {
        for (const OutsideImage& earlier : images)
            if (earlier.flat.file.filename() == file.filename())
                throw InputError("--image " + file.string() + " and " + earlier.flat.file.string() +
                                 " have the same name: their rows and heat maps would be one; "
                                 "rename one");
        images.push_back(readOutsideImage(file, o.input));
        anyDeep |= images.back().deep.has_value();
    }
    if (images.empty())
        applyResolution(o.width, o.height, scene);
    else
        applyResolution(o.width.value_or(images.front().flat.width),
                        o.height.value_or(images.front().flat.height), scene);
    for (const OutsideImage& outside : images)
        if (const ForeignImage& f = outside.flat;
            f.width != scene.camera.width || f.height != scene.camera.height)
            throw InputError(strprintf("%s is %dx%d but the scene renders %dx%d", f.file.c_str(),
                                       f.width, f.height, scene.camera.width, scene.camera.height));
    checkThresholds(o.imageThresholds);
    const std::vector<std::string> ids =
        o.strategy.empty() ? std::vector<std::string>{} : selectStrategies(o.strategy);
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

    if (o.debugPixel && !anyDeep)
        throw InputError("--debug-pixel: only a deep --image has surface lists to print");
    if (o.debugPixel &&
        (o.debugPixel->first >= scene.camera.width || o.debugPixel->second >= scene.camera.height))
        throw InputError(strprintf("--debug-pixel %d,%d is outside the %dx%d image",
                                   o.debugPixel->first, o.debugPixel->second, scene.camera.width,
                                   scene.camera.height));
    Truths truths(input, scene.background, o.threads, anyDeep);
    const ReferenceResult& reference = truths.composited();
    out << strprintf("scene %s, %dx%d, %d threads: reference %.2f ms, %llu edge-ambiguous pixels "
                     "(a boundary edge within a sub-pixel of the centre: a GPU may differ there, "
                     "oitref's strategies may not)\n",
                     o.scene.c_str(), scene.camera.width, scene.camera.height, o.threads,
                     reference.stats.totalMs,
                     (unsigned long long)reference.stats.edgeAmbiguousPixels);
    out << strprintf("%-20s %-11s %10s %10s %10s %7s %9s %10s %9s %7s %8s  %s\n", "strategy",
                     "class", "max abs", "mean abs", "RMSE", "PSNR", "% >1/255", "over bound", "ms",
                     "x ref", "B/pixel", "result");
    RenderOptions renderOptions{o.threads, o.mode, o.strategyOptions};
    renderOptions.lightGrid = o.lightGrid;
    Renderer renderer(renderOptions);
    checkStrategies(renderer, ids, scene);
    Image image;
    bool failed = false;
    // Per class (in the order of ToleranceClass): strategies judged, and those that kept their
    // guarantee.
    std::map<std::pair<ToleranceClass, std::string>, std::pair<int, int>> byClass;
    for (const std::string& id : ids) {
        const StrategyEntry& entry = *findStrategy(id);
        const ReferenceResult& truth = truths.of(entry);
        RenderStats stats;
        try {
            stats = renderer.render(input, scene.background, id, image);
        } catch (const std::invalid_argument& e) {
            throw InputError(id + ": " + e.what());
        }
        for (const std::string& w : stats.report.warnings)
            out << strprintf("  %s: warning: %s\n", id.c_str(), w.c_str());
        if (stats.geometry.nonFinite > 0)
            out << strprintf("  %s: warning: %llu triangles dropped: their clip coordinates are "
                             "not finite\n",
                             id.c_str(), (unsigned long long)stats.geometry.nonFinite);
        const ImageComparison c = compareImages(image, truth.image, 1.0 / 255.0, {},
                                                path(strategyFileStem(id) + ".error.png"));
        const Verdict v = judge(image, truth, guaranteeFor(entry, o), {o.strict, o.tolerance});
        const bool judged = v.guarantee.kind != ToleranceClass::Approximate;
        failed |= !v.pass;
        auto& [count, passed] = byClass[{v.guarantee.kind, guaranteeName(v.guarantee)}];
        ++count;
        passed += v.pass ? 1 : 0;
        out << strprintf(
            "%-20s %-11s %10.3e %10.3e %10.3e %7.2f %9.4g %10s %9.2f %7.2f %8.1f  %s\n", id.c_str(),
            guaranteeName(v.guarantee).c_str(), c.maxAbs, c.meanAbs, c.rmse, c.psnr,
            100.0 * c.shareOver8Bit, judged ? std::to_string(v.overBound).c_str() : "-",
            stats.totalMs, stats.totalMs / truth.stats.totalMs, stats.bytesPerPixel,
            !v.pass  ? "FAIL"
            : judged ? "pass"
                     : "reported");
        printClassDetails(id, v, o, out);
        if (!v.pass)
            out << strprintf(
                "  worst pixel %d,%d at %.3g times its bound (%llu of the pixels over it "
                "edge-ambiguous); reproduce: oitref render --scene '%s' --strategy %s --width "
                "%d --height %d --debug-pixel %d,%d%s\n",
                v.worstX, v.worstY, v.worstRatio, (unsigned long long)v.ambiguousOver,
                o.scene.c_str(), id.c_str(), scene.camera.width, scene.camera.height, v.worstX,
                v.worstY, o.strategyOptions.commandLine(findStrategy(id)->options).c_str());
        if (staged) writeExr(staged->path(strategyFileStem(id) + ".exr"), {image});
    }
    int imagesPassed = 0;
    for (const OutsideImage& outside : images)
        imagesPassed += validateImage(
            outside, scene, draws, reference, o,
            path("image-" + outside.flat.file.filename().string() + ".error.png"), out);
    failed |= imagesPassed < int(o.images.size());
    std::string summary;
    if (!o.images.empty())
        summary += strprintf(" image: %d of %zu pass;", imagesPassed, o.images.size());
    for (const auto& [key, counts] : byClass)
        summary +=
            key.first == ToleranceClass::Approximate
                ? strprintf(" %s: %d reported;", key.second.c_str(), counts.first)
                : strprintf(" %s: %d of %d pass;", key.second.c_str(), counts.second, counts.first);
    out << "verdict by class:" << summary << "\n";
    if (frames > 1) failed |= validateFrames(scene, draws, frames, ids, renderer, o, out);
    if (staged) {
        writeExr(staged->path("reference.exr"),
                 {reference.image, reference.edgeAmbiguous, reference.magnitude});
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
