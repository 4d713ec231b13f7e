// `oitref validate` (validate_command.h): the inputs checked before any work, then per frame the
// ground truth, each strategy's render, its figures and its verdict by its tolerance class, and
// the ending (the tables, the staged images, the results files).
#include "validate_command.h"

#include "atomic_file.h"
#include "command_common.h"
#include "deep_image.h"
#include "heat_map.h"
#include "image_io.h"
#include "outside_image.h"
#include "printf.h"
#include "progress_bar.h"
#include "stats_json.h"
#include "validate_files.h"
#include "validate_results.h"
#include "validate_tables.h"
#include "verdict.h"

#include "oit/registry.h"
#include "oit/renderer.h"
#include "raster/executor.h"
#include "reference/reference_renderer.h"
#include "scenes/input_file.h"

#include <algorithm>
#include <cmath>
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

// What the images and options ask of the prepared scene, checked before any work: the images'
// size, the thresholds, the debug pixel.
void checkAgainstScene(const ValidateCommandOptions& o, const std::vector<OutsideImage>& images,
                       bool anyDeep, const Scene& scene) {
    for (const OutsideImage& outside : images)
        if (const ForeignImage& f = outside.flat;
            f.width != scene.camera.width || f.height != scene.camera.height)
            throw InputError(strprintf("%s is %dx%d but the scene renders %dx%d", f.file.c_str(),
                                       f.width, f.height, scene.camera.width, scene.camera.height));
    checkThresholds(o.imageThresholds);
    if (o.debugPixel && !anyDeep)
        throw InputError("--debug-pixel: only a deep --image has surface lists to print");
    if (o.debugPixel &&
        (o.debugPixel->first >= scene.camera.width || o.debugPixel->second >= scene.camera.height))
        throw InputError(strprintf("--debug-pixel %d,%d is outside the %dx%d image",
                                   o.debugPixel->first, o.debugPixel->second, scene.camera.width,
                                   scene.camera.height));
}

// --json and --csv, checked before the work.
void checkResultsFiles(const ValidateCommandOptions& o) {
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
}

// The results document's figures before any frame: the run's settings and each strategy's
// guarantee and options.
ValidateResults startResults(const ValidateCommandOptions& o, const Scene& scene, int first,
                             int frames, const std::vector<std::string>& ids) {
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
    for (const std::string& id : ids) {
        const StrategyEntry& entry = *findStrategy(id);
        StrategyResult& s = results.strategies.emplace_back();
        s.id = id;
        s.guarantee = guaranteeFor(entry, o);
        s.options = nlohmann::json::object();
        for (const OptionSpec* spec : entry.options)
            s.options[std::string(spec->name)] = std::string(o.strategyOptions.text(*spec));
    }
    return results;
}

// What the frames of a run share.
struct FrameWork {
    const ValidateCommandOptions& o;
    const PreparedScene& prepared;
    const std::vector<OutsideImage>& images;
    bool anyDeep;
    Renderer& renderer;
    ProgressBar& bar;
    OutputFiles& files;
    const Executor& metrics;
    int nameFrames;  // file names: STRATEGY.png, or STRATEGY.FRAME.png for more than one frame
    std::ostream& out;
};

// One strategy's render of frame `f`, its figures against its truth, its verdict and its files.
void validateStrategyFrame(FrameWork& w, StrategyResult& s, const FrameInput& input, int f,
                           Truths& truths, Image& image) {
    const ValidateCommandOptions& o = w.o;
    const Scene& scene = w.prepared.scene;
    const int first = w.prepared.first;
    const StrategyEntry& entry = *findStrategy(s.id);
    const ReferenceResult& t = truths.of(entry);
    RenderStats stats;
    w.bar.begin(strprintf("%s frame %d", s.id.c_str(), f));
    try {
        stats = w.renderer.render(input, scene.background, s.id, image);
        w.bar.end();
    } catch (const std::invalid_argument& e) {
        throw InputError(s.id + ": " + e.what());
    }
    if (f == first) {
        for (const std::string& warning : stats.report.warnings)
            w.out << strprintf("  %s: warning: %s\n", s.id.c_str(), warning.c_str());
        if (stats.geometry.nonFinite > 0)
            w.out << strprintf("  %s: warning: %llu triangles dropped: their clip "
                               "coordinates are not finite\n",
                               s.id.c_str(), (unsigned long long)stats.geometry.nonFinite);
    }
    StrategyFrame& r = s.frames.emplace_back();
    const std::string stem = frameFileStem(s.id, f, w.nameFrames);
    r.frame = f;
    r.error = compareImages(image, t.image, 1.0 / 255.0, {},
                            w.files.add(r.files, "error", stem + ".error.png"));
    r.verdict = judge(image, t, s.guarantee, {o.strict, o.tolerance});
    r.perceptual = perceptualScores(
        displayImage(image.color, image.width, image.height), truths.perceptual(entry),
        perceptualMaps(w.files, r.files, stem, image.width, image.height), &w.metrics);
    r.ms = stats.totalMs;
    r.referenceMs = t.stats.totalMs;
    r.bytesPerPixel = stats.bytesPerPixel;
    r.strategyBufferBytes = stats.strategyBufferBytes;
    r.stats = statsJson({o.scene, f, scene.frameCount()}, stats);
    if (const auto exr = w.files.add(r.files, "exr", stem + ".exr")) writeExr(*exr, {image});
    if (const auto png = w.files.add(r.files, "image", stem + ".png")) writePng(*png, image);
    s.pass &= r.verdict.pass;
    if (!r.verdict.pass && s.reproduce.empty())
        s.reproduce =
            strprintf("oitref render --scene '%s' --strategy %s --width %d --height %d%s "
                      "--debug-pixel %d,%d%s",
                      o.scene.c_str(), s.id.c_str(), scene.camera.width, scene.camera.height,
                      f > 0 ? strprintf(" --frames %d", f + 1).c_str() : "", r.verdict.worstX,
                      r.verdict.worstY, o.strategyOptions.commandLine(entry.options).c_str());
    if (f == first) printStrategyRow(s, r, o, w.out);
}

// The truth's figures of frame `f` (depth complexity) and its files.
void writeTruthFrame(FrameWork& w, TruthFrame& truth, const ReferenceResult& reference, int f) {
    const Scene& scene = w.prepared.scene;
    // Depth complexity: transparent surfaces in front of the first opaque one (seed 000
    // Fig. 9, seed 001 Fig. 4.2d).
    const std::vector<std::uint32_t>& count = reference.image.transparentCount;
    truth.maxDepthComplexity =
        count.empty() ? 0 : int(*std::max_element(count.begin(), count.end()));
    const std::string stem = frameFileStem("reference", f, w.nameFrames);
    if (const auto exr = w.files.add(truth.files, "exr", stem + ".exr"))
        writeExr(*exr, {reference.image, reference.edgeAmbiguous, reference.magnitude});
    if (const auto png = w.files.add(truth.files, "image", stem + ".png"))
        writePng(*png, reference.image);
    if (const auto map = w.files.add(truth.files, "depth_complexity",
                                     frameFileStem("depth-complexity", f, w.nameFrames) + ".png"))
        writeHeatMapPng(*map, scene.camera.width, scene.camera.height,
                        std::vector<float>(count.begin(), count.end()),
                        float(truth.maxDepthComplexity));
}

// Frame `f`: its truths, every strategy's row, the outside images on the first frame.
void validateFrame(FrameWork& w, ValidateResults& results, int f, Image& image) {
    const ValidateCommandOptions& o = w.o;
    const Scene& scene = w.prepared.scene;
    const bool first = f == w.prepared.first;
    const FrameInput input = w.prepared.input(f);
    Truths truths(input, scene.background, o.threads, first && w.anyDeep, w.bar, f, w.metrics);
    const ReferenceResult& reference = truths.composited();
    TruthFrame& truth = results.truth.emplace_back();
    truth.frame = f;
    truth.ms = reference.stats.totalMs;
    truth.edgeAmbiguousPixels = reference.stats.edgeAmbiguousPixels;
    truth.stats = referenceStatsJson({o.scene, f, scene.frameCount()}, reference.stats);
    if (first) printTableHead(o.scene, scene, o.threads, reference.stats, w.out);
    for (StrategyResult& s : results.strategies)
        validateStrategyFrame(w, s, input, f, truths, image);
    if (first)
        for (const OutsideImage& outside : w.images)
            results.images.push_back(validateImage(outside, scene, w.prepared.draws, reference,
                                                   truths.perceptual(), f, o, w.files, w.metrics,
                                                   w.out));
    writeTruthFrame(w, truth, reference, f);
}

// The ending: popping, the tables, the verdict; the staged images committed, then the results.
int finish(const ValidateCommandOptions& o, ValidateResults& results,
           std::optional<StagedOutput>& staged, std::ostream& out) {
    for (StrategyResult& s : results.strategies) {
        std::vector<double> meanAbs;
        for (const StrategyFrame& f : s.frames) meanAbs.push_back(f.error.meanAbs);
        s.popping = popping(meanAbs);
    }
    printClassSummary(results, out);
    if (results.frames > 1) printTemporalTable(results, out);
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

}  // namespace

int runValidate(const ValidateCommandOptions& o, std::ostream& out, std::ostream& err) {
    if (o.tolerance && !(std::isfinite(*o.tolerance) && *o.tolerance >= 0))
        throw InputError(strprintf("--tolerance %g: expected a finite number >= 0", *o.tolerance));
    Scene loaded = loadCommandScene(o.scene, out, "warning: ");
    // The images are read and checked before anything is rendered; the scene renders at the
    // size of the first unless --width or --height says otherwise.
    const std::vector<OutsideImage> images = readOutsideImages(o.images, o.input);
    const bool anyDeep = std::any_of(images.begin(), images.end(),
                                     [](const OutsideImage& i) { return i.deep.has_value(); });
    FrameRequest request{.width = o.width,
                         .height = o.height,
                         .first = o.firstFrame,
                         .firstFlag = "--first-frame",
                         .count = o.frames,
                         .allFrames = false};
    if (!images.empty()) {
        request.width = o.width.value_or(images.front().flat.width);
        request.height = o.height.value_or(images.front().flat.height);
    }
    const PreparedScene prepared(std::move(loaded), o.scene, request);
    const Scene& scene = prepared.scene;
    checkAgainstScene(o, images, anyDeep, scene);
    const std::vector<std::string> ids =
        o.strategy.empty() ? std::vector<std::string>{} : selectStrategies(o.strategy);
    checkResultsFiles(o);
    std::optional<StagedOutput> staged;
    if (o.out) openStagedOutput(staged, *o.out);
    OutputFiles files(staged);

    const int frames = prepared.end - prepared.first;
    ValidateResults results = startResults(o, scene, prepared.first, frames, ids);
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
    FrameWork work{o,       prepared, images,
                   anyDeep, renderer, bar,
                   files,   metrics,  frames == 1 ? 1 : scene.frameCount(),
                   out};
    Image image;  // reused: every render overwrites all of it
    for (int f = prepared.first; f < prepared.end; ++f) validateFrame(work, results, f, image);
    return finish(o, results, staged, out);
}

}  // namespace oitref
