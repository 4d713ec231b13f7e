// `oitref validate` (validate_command.h): the ground truth, each strategy's render, their
// figures, and each strategy's verdict by its tolerance class.
#include "validate_command.h"

#include "command_common.h"
#include "deep_image.h"
#include "image_io.h"
#include "printf.h"
#include "progress_bar.h"
#include "ssim.h"
#include "staged_output.h"
#include "stats_json.h"
#include "validate_results.h"
#include "verdict.h"

#include "oit/registry.h"
#include "oit/renderer.h"
#include "raster/executor.h"
#include "reference/reference_renderer.h"
#include "scenes/input_file.h"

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
    // `executor`: where the perceptual metrics' filters run.
    Truths(const FrameInput& input, const glm::vec4& background, int threads, bool recordSurfaces,
           ProgressBar& bar, int frame, const Executor& executor)
        : input_(input), background_(background), threads_(threads),
          recordSurfaces_(recordSurfaces), bar_(bar), frame_(frame), executor_(executor) {}
    const ReferenceResult& of(const StrategyEntry& entry) { return get(entry.ignoresAlpha); }
    const ReferenceResult& composited() { return get(false); }
    // What the perceptual metrics see of the truth a strategy is compared with, prepared once.
    const PerceptualReference& perceptual(const StrategyEntry& entry) {
        return perceptual(entry.ignoresAlpha);
    }
    const PerceptualReference& perceptual(bool allOpaque = false) {
        std::optional<PerceptualReference>& p = allOpaque ? opaqueSeen_ : compositedSeen_;
        if (!p) {
            const Image& image = get(allOpaque).image;
            p = preparePerceptualReference(displayImage(image.color, image.width, image.height),
                                           &executor_);
        }
        return *p;
    }

private:
    const ReferenceResult& get(bool allOpaque) {
        std::optional<ReferenceResult>& r = allOpaque ? opaque_ : composited_;
        if (!r) {
            ReferenceOptions options;
            options.threads = threads_;
            options.allOpaque = allOpaque;
            options.recordSurfaces = recordSurfaces_ && !allOpaque;
            options.progress = bar_.tiles();
            bar_.begin(
                strprintf("%s frame %d", allOpaque ? "reference (opaque)" : "reference", frame_));
            r = renderReference(input_, background_, options);
            bar_.end();
        }
        return *r;
    }

    FrameInput input_;
    glm::vec4 background_;
    int threads_;
    bool recordSurfaces_;
    ProgressBar& bar_;
    int frame_;
    const Executor& executor_;
    std::optional<ReferenceResult> composited_, opaque_;
    std::optional<PerceptualReference> compositedSeen_, opaqueSeen_;
};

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

// The files of --out: each one's name recorded under its role in a results map, and where to
// write it in the staging folder; nothing without --out.
class OutputFiles {
public:
    explicit OutputFiles(std::optional<StagedOutput>& staged) : staged_(staged) {}
    std::optional<std::filesystem::path> add(std::map<std::string, std::string>& files,
                                             const std::string& role, const std::string& name) {
        if (!staged_) return std::nullopt;
        files[role] = name;
        return staged_->path(name);
    }

private:
    std::optional<StagedOutput>& staged_;
};

// The SSIM and FLIP heat maps of a comparison, recorded under their roles; none for SSIM where
// it does not apply (an image under its window).
PerceptualMaps perceptualMaps(OutputFiles& files, std::map<std::string, std::string>& roles,
                              const std::string& stem, int width, int height) {
    PerceptualMaps maps;
    if (ssimApplies(width, height)) maps.ssim = files.add(roles, "ssim", stem + ".ssim.png");
    maps.flip = files.add(roles, "flip", stem + ".flip.png");
    return maps;
}

// SSIM's column: its mean on luminance, or - where it does not apply.
std::string ssimText(const PerceptualScores& p) {
    return p.ssimLuminance ? strprintf("%.4f", *p.ssimLuminance) : "-";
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
ImageResult validateImage(const OutsideImage& outside, const Scene& scene,
                          const std::vector<Draw>& draws, const ReferenceResult& reference,
                          const PerceptualReference& truthSeen, int frame,
                          const ValidateCommandOptions& o, OutputFiles& files,
                          const Executor& executor, std::ostream& out) {
    const ForeignImage& image = outside.flat;
    const CompareThresholds& t = o.imageThresholds;
    const std::string name = image.file.filename().string();
    ImageResult result;
    const std::string stem = "image-" + name;
    ImageComparison c = compareImages(image, reference.image, t, reference.edgeAmbiguous,
                                      files.add(result.files, "error", stem + ".error.png"));
    result.perceptual = perceptualScores(
        displayImage(image.value, image.width, image.height), truthSeen,
        perceptualMaps(files, result.files, stem, image.width, image.height), &executor);
    std::optional<DeepListComparison> lists;
    std::optional<DeepImage> truthLists;  // the truth's surfaces, for a deep image
    if (outside.deep) {
        truthLists = referenceDeepImage(reference, draws, scene.background);
        lists = compareDeepLists(*outside.deep, *truthLists, reference.edgeAmbiguous);
        const double judged = double(reference.image.color.size() - c.excluded);
        c.pass = c.pass && 100.0 * double(lists->pixelsDiffering) <= t.failPercent * judged;
    }
    out << strprintf("%-20s %-11s %10.3e %10.3e %10.3e %7.2f %9.4g %10llu %9s %7s %8s %7s %7.4f  "
                     "%s\n",
                     name.c_str(), "image", c.maxAbs, c.meanAbs, c.rmse, c.psnr,
                     100.0 * c.shareOver8Bit, (unsigned long long)c.pixelsOverTolerance, "-", "-",
                     "-", ssimText(result.perceptual).c_str(), result.perceptual.flip,
                     c.pass ? "pass" : "FAIL");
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
    result.name = name;
    result.frame = frame;
    result.file = image.file.string();
    result.encoding = image.encoding;
    result.thresholds = t;
    result.error = c;
    result.lists = lists;
    result.pass = c.pass;
    return result;
}

// The settings that decide the renders and the verdicts, for the results document.
nlohmann::json optionsJson(const ValidateCommandOptions& o) {
    const CompareThresholds& t = o.imageThresholds;
    return {{"threads", o.threads},
            {"mode", o.mode == ExecutionMode::TileParallel ? "tile" : "contended"},
            {"tolerance", o.tolerance ? nlohmann::json(*o.tolerance) : nlohmann::json(nullptr)},
            {"exact", o.exact},
            {"strict", o.strict},
            {"light_grid",
             {{"culling", std::string(lightCullingName(o.lightGrid.culling))},
              {"cell_size", o.lightGrid.cellSize},
              {"slices", o.lightGrid.depthSlices}}},
            {"image_thresholds",
             {{"fail", t.fail},
              {"fail_percent", t.failPercent},
              {"hard_fail", t.hardFail ? nlohmann::json(*t.hardFail) : nlohmann::json(nullptr)}}}};
}

// A strategy's row of the main table (frame 0) and what its class has to say.
void printStrategyRow(const StrategyResult& s, const StrategyFrame& r,
                      const ValidateCommandOptions& o, std::ostream& out) {
    const Verdict& v = r.verdict;
    const ImageComparison& c = r.error;
    const bool judged = v.guarantee.kind != ToleranceClass::Approximate;
    out << strprintf("%-20s %-11s %10.3e %10.3e %10.3e %7.2f %9.4g %10s %9.2f %7.2f %8.1f %7s "
                     "%7.4f  %s\n",
                     s.id.c_str(), guaranteeName(v.guarantee).c_str(), c.maxAbs, c.meanAbs, c.rmse,
                     c.psnr, 100.0 * c.shareOver8Bit,
                     judged ? std::to_string(v.overBound).c_str() : "-", r.ms,
                     r.referenceMs > 0 ? r.ms / r.referenceMs : 0.0, r.bytesPerPixel,
                     ssimText(r.perceptual).c_str(), r.perceptual.flip,
                     !v.pass  ? "FAIL"
                     : judged ? "pass"
                              : "reported");
    printClassDetails(s.id, v, o, out);
    if (!v.pass)
        out << strprintf("  worst pixel %d,%d at %.3g times its bound (%llu of the pixels over it "
                         "edge-ambiguous); reproduce: %s\n",
                         v.worstX, v.worstY, v.worstRatio, (unsigned long long)v.ambiguousOver,
                         s.reproduce.c_str());
}

// "verdict by class:" over every frame (the results' "classes") and the images.
void printClassSummary(const ValidateResults& results, std::ostream& out) {
    std::string summary;
    if (!results.images.empty()) {
        const auto passed = std::count_if(results.images.begin(), results.images.end(),
                                          [](const ImageResult& i) { return i.pass; });
        summary += strprintf(" image: %d of %zu pass;", int(passed), results.images.size());
    }
    for (const nlohmann::json& c : classesJson(classTallies(results))) {
        const std::string name = c["class"];
        summary += c["kind"] == "approximate"
                       ? strprintf(" %s: %d reported;", name.c_str(), c["strategies"].get<int>())
                       : strprintf(" %s: %d of %d pass;", name.c_str(), c["passed"].get<int>(),
                                   c["strategies"].get<int>());
    }
    out << "verdict by class:" << summary << "\n";
}

// The temporal-stability table: every strategy's mean abs error per frame and its popping
// (seed 001 Fig. 4.1), with the frames where it broke its guarantee.
void printTemporalTable(const ValidateResults& results, std::ostream& out) {
    out << strprintf("temporal stability over %d frames (mean abs error per frame; popping = its "
                     "change from one frame to the next):\n",
                     results.frames);
    out << strprintf("%-20s %12s %12s  %s\n", "strategy", "popping max", "popping mean",
                     "mean abs per frame");
    for (const StrategyResult& s : results.strategies) {
        std::string perFrame, failures;
        for (const StrategyFrame& f : s.frames) {
            perFrame += strprintf(" %.3e", f.error.meanAbs);
            if (!f.verdict.pass)
                failures +=
                    strprintf(" frame %d at %d,%d;", f.frame, f.verdict.worstX, f.verdict.worstY);
        }
        out << strprintf("%-20s %12.3e %12.3e %s\n", s.id.c_str(), s.popping.max, s.popping.mean,
                         perFrame.c_str());
        if (!failures.empty())
            out << strprintf("  %s FAIL (over its bound):%s the first: %s\n", s.id.c_str(),
                             failures.c_str(), s.reproduce.c_str());
    }
}

}  // namespace

int runValidate(const ValidateCommandOptions& o, std::ostream& out, std::ostream& err) {
    if (o.tolerance && !(std::isfinite(*o.tolerance) && *o.tolerance >= 0))
        throw InputError(strprintf("--tolerance %g: expected a finite number >= 0", *o.tolerance));
    Scene loaded = loadCommandScene(o.scene, out, "warning: ");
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
    FrameRequest request{.width = o.width,
                         .height = o.height,
                         .first = o.firstFrame,
                         .firstFlag = "--first-frame",
                         .count = o.frames};
    if (!images.empty()) {
        request.width = o.width.value_or(images.front().flat.width);
        request.height = o.height.value_or(images.front().flat.height);
    }
    const PreparedScene prepared(std::move(loaded), o.scene, request);
    const Scene& scene = prepared.scene;
    const std::vector<Draw>& draws = prepared.draws;
    for (const OutsideImage& outside : images)
        if (const ForeignImage& f = outside.flat;
            f.width != scene.camera.width || f.height != scene.camera.height)
            throw InputError(strprintf("%s is %dx%d but the scene renders %dx%d", f.file.c_str(),
                                       f.width, f.height, scene.camera.width, scene.camera.height));
    checkThresholds(o.imageThresholds);
    const std::vector<std::string> ids =
        o.strategy.empty() ? std::vector<std::string>{} : selectStrategies(o.strategy);
    const int first = prepared.first, end = prepared.end, frames = end - first;
    if (o.debugPixel && !anyDeep)
        throw InputError("--debug-pixel: only a deep --image has surface lists to print");
    if (o.debugPixel &&
        (o.debugPixel->first >= scene.camera.width || o.debugPixel->second >= scene.camera.height))
        throw InputError(strprintf("--debug-pixel %d,%d is outside the %dx%d image",
                                   o.debugPixel->first, o.debugPixel->second, scene.camera.width,
                                   scene.camera.height));
    // The results files are checked before the work, so that a path that cannot be written fails
    // at once and not after minutes of rendering; they may go into --out, which the run makes.
    // The scene and the images are read by now: a results file may be none of them.
    for (const auto& results : {std::pair{o.json, "--json"}, std::pair{o.csv, "--csv"}}) {
        // Not a structured binding: clang 14 (the sanitizer build) cannot capture one.
        const std::optional<std::filesystem::path>& file = results.first;
        const char* const flag = results.second;
        if (!file) continue;
        checkWritableFile(*file, flag, o.out);
        checkNotAnInput(*file, flag);
        const auto same = [&](const std::filesystem::path& p) {
            return normalPath(*file) == normalPath(p) || sameFile(*file, p);
        };
        const bool isJson = flag == std::string("--json");
        const char* other = isJson && o.csv && same(*o.csv)                       ? "--csv"
                            : std::any_of(o.images.begin(), o.images.end(), same) ? "an --image"
                            : o.out && same(*o.out)                               ? "--out"
                                                                                  : nullptr;
        if (other)
            throw InputError(strprintf("%s %s: the same path as %s", flag, file->c_str(), other));
    }
    std::optional<StagedOutput> staged;
    if (o.out) openStagedOutput(staged, *o.out);
    OutputFiles files(staged);

    ValidateResults results;
    results.command = o.command;
    results.scene = o.scene;
    results.width = scene.camera.width;
    results.height = scene.camera.height;
    results.frames = frames;
    results.firstFrame = first;
    results.options = optionsJson(o);
    // Relative to the JSON file's folder, so that the two can move together (oitref report
    // finds the images from there).
    if (o.out)
        results.out =
            (o.json ? std::filesystem::absolute(*o.out).lexically_normal().lexically_relative(
                          std::filesystem::absolute(*o.json).parent_path().lexically_normal())
                    : *o.out)
                .string();
    // One job per strategy and frame, the ground truth's per frame, and a second truth per
    // frame, all opaque, when a strategy ignores alpha.
    const bool opaqueTruth = std::any_of(ids.begin(), ids.end(), [](const std::string& id) {
        return findStrategy(id)->ignoresAlpha;
    });
    ProgressBar bar(err, o.progress, frames * (int(ids.size()) + 1 + (opaqueTruth ? 1 : 0)));
    RenderOptions renderOptions{o.threads, o.mode, o.strategyOptions};
    renderOptions.lightGrid = o.lightGrid;
    renderOptions.progress = bar.tiles();
    Renderer renderer(renderOptions);
    checkStrategies(renderer, ids, scene);
    const Executor metrics(o.threads);  // the perceptual metrics' filters, a row per item
    for (const std::string& id : ids) {
        const StrategyEntry& entry = *findStrategy(id);
        StrategyResult& s = results.strategies.emplace_back();
        s.id = id;
        s.guarantee = guaranteeFor(entry, o);
        s.options = nlohmann::json::object();
        for (const OptionSpec* spec : entry.options)
            s.options[std::string(spec->name)] = std::string(o.strategyOptions.text(*spec));
    }
    // File names: STRATEGY.png, or STRATEGY.FRAME.png for more than one frame.
    const int nameFrames = frames == 1 ? 1 : scene.frameCount();
    Image image;
    for (int f = first; f < end; ++f) {
        const FrameInput input = prepared.input(f);
        Truths truths(input, scene.background, o.threads, f == first && anyDeep, bar, f, metrics);
        const ReferenceResult& reference = truths.composited();
        TruthFrame& truth = results.truth.emplace_back();
        truth.frame = f;
        truth.ms = reference.stats.totalMs;
        truth.edgeAmbiguousPixels = reference.stats.edgeAmbiguousPixels;
        truth.stats = referenceStatsJson({o.scene, f, scene.frameCount()}, reference.stats);
        if (f == first) {
            out << strprintf("scene %s, %dx%d, %d threads: reference %.2f ms, %llu edge-ambiguous "
                             "pixels (a boundary edge within a sub-pixel of the centre: a GPU may "
                             "differ there, oitref's strategies may not)\n",
                             o.scene.c_str(), scene.camera.width, scene.camera.height, o.threads,
                             reference.stats.totalMs,
                             (unsigned long long)reference.stats.edgeAmbiguousPixels);
            out << strprintf("%-20s %-11s %10s %10s %10s %7s %9s %10s %9s %7s %8s %7s %7s  %s\n",
                             "strategy", "class", "max abs", "mean abs", "RMSE", "PSNR", "% >1/255",
                             "over bound", "ms", "x ref", "B/pixel", "SSIM", "FLIP", "result");
        }
        for (StrategyResult& s : results.strategies) {
            const StrategyEntry& entry = *findStrategy(s.id);
            const ReferenceResult& t = truths.of(entry);
            RenderStats stats;
            bar.begin(strprintf("%s frame %d", s.id.c_str(), f));
            try {
                stats = renderer.render(input, scene.background, s.id, image);
                bar.end();
            } catch (const std::invalid_argument& e) {
                throw InputError(s.id + ": " + e.what());
            }
            if (f == first) {
                for (const std::string& w : stats.report.warnings)
                    out << strprintf("  %s: warning: %s\n", s.id.c_str(), w.c_str());
                if (stats.geometry.nonFinite > 0)
                    out << strprintf("  %s: warning: %llu triangles dropped: their clip "
                                     "coordinates are not finite\n",
                                     s.id.c_str(), (unsigned long long)stats.geometry.nonFinite);
            }
            StrategyFrame& r = s.frames.emplace_back();
            const std::string stem = frameFileStem(s.id, f, nameFrames);
            r.frame = f;
            r.error = compareImages(image, t.image, 1.0 / 255.0, {},
                                    files.add(r.files, "error", stem + ".error.png"));
            r.verdict = judge(image, t, s.guarantee, {o.strict, o.tolerance});
            r.perceptual = perceptualScores(
                displayImage(image.color, image.width, image.height), truths.perceptual(entry),
                perceptualMaps(files, r.files, stem, image.width, image.height), &metrics);
            r.ms = stats.totalMs;
            r.referenceMs = t.stats.totalMs;
            r.bytesPerPixel = stats.bytesPerPixel;
            r.strategyBufferBytes = stats.strategyBufferBytes;
            r.stats = statsJson({o.scene, f, scene.frameCount()}, stats);
            if (const auto exr = files.add(r.files, "exr", stem + ".exr")) writeExr(*exr, {image});
            if (const auto png = files.add(r.files, "image", stem + ".png")) writePng(*png, image);
            s.pass &= r.verdict.pass;
            if (!r.verdict.pass && s.reproduce.empty())
                s.reproduce = strprintf(
                    "oitref render --scene '%s' --strategy %s --width %d --height %d%s "
                    "--debug-pixel %d,%d%s",
                    o.scene.c_str(), s.id.c_str(), scene.camera.width, scene.camera.height,
                    f > 0 ? strprintf(" --frames %d", f + 1).c_str() : "", r.verdict.worstX,
                    r.verdict.worstY, o.strategyOptions.commandLine(entry.options).c_str());
            if (f == first) printStrategyRow(s, r, o, out);
        }
        if (f == first) {
            for (const OutsideImage& outside : images)
                results.images.push_back(validateImage(outside, scene, draws, reference,
                                                       truths.perceptual(), f, o, files, metrics,
                                                       out));
        }
        // Depth complexity: transparent surfaces in front of the first opaque one (seed 000
        // Fig. 9, seed 001 Fig. 4.2d).
        const std::vector<std::uint32_t>& count = reference.image.transparentCount;
        truth.maxDepthComplexity =
            count.empty() ? 0 : int(*std::max_element(count.begin(), count.end()));
        const std::string stem = frameFileStem("reference", f, nameFrames);
        if (const auto exr = files.add(truth.files, "exr", stem + ".exr"))
            writeExr(*exr, {reference.image, reference.edgeAmbiguous, reference.magnitude});
        if (const auto png = files.add(truth.files, "image", stem + ".png"))
            writePng(*png, reference.image);
        if (const auto map = files.add(truth.files, "depth_complexity",
                                       frameFileStem("depth-complexity", f, nameFrames) + ".png"))
            writeHeatMapPng(*map, scene.camera.width, scene.camera.height,
                            std::vector<float>(count.begin(), count.end()),
                            float(truth.maxDepthComplexity));
    }
    for (StrategyResult& s : results.strategies) {
        std::vector<double> meanAbs;
        for (const StrategyFrame& f : s.frames) meanAbs.push_back(f.error.meanAbs);
        s.popping = popping(meanAbs);
    }
    printClassSummary(results, out);
    if (frames > 1) printTemporalTable(results, out);
    results.pass = std::all_of(results.strategies.begin(), results.strategies.end(),
                               [](const StrategyResult& s) { return s.pass; }) &&
                   std::all_of(results.images.begin(), results.images.end(),
                               [](const ImageResult& i) { return i.pass; });
    results.exitCode = results.pass ? 0 : 3;
    // The images first, the results JSON last: its presence says that the run is complete
    // (oitref sweep takes it so).
    if (staged) {
        staged->commit();
        out << strprintf("images and heat maps (inferno, black 0 to yellow = maximum) in %s; "
                         "depth complexity up to %d layers\n",
                         staged->destination().c_str(), results.truth.front().maxDepthComplexity);
    }
    if (o.csv) writeTextFile(*o.csv, resultsCsv(results));
    if (o.json) writeTextFile(*o.json, resultsJson(results).dump(2) + "\n");
    return results.exitCode;
}

}  // namespace oitref
