// The results document of `oitref validate` as JSON and as CSV (validate_results.h): the keys
// and columns that docs/results-schema.md and app/results.schema.json describe.
#include "validate_results.h"

#include "build_info.h"
#include "exit_status.h"
#include "printf.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace oitref {

namespace {

using nlohmann::json;

json figure(double v) {
    return figureJson(v);
}

json optionalFigure(const std::optional<double>& v) {
    return v ? figure(*v) : json(nullptr);
}

json pixel(int x, int y) {
    return x < 0 ? json(nullptr) : json::array({x, y});
}

json errorJson(const ImageComparison& c) {
    return {{"max_abs", figure(c.maxAbs)},
            {"mean_abs", figure(c.meanAbs)},
            {"rmse", figure(c.rmse)},
            {"psnr", figure(c.psnr)},
            {"share_over_8bit", figure(c.shareOver8Bit)},
            {"channels", c.channels},
            {"worst", pixel(c.worstX, c.worstY)}};
}

json perceptualJson(const PerceptualScores& p) {
    json ssim = nullptr;
    if (p.ssimLuminance)
        ssim = {{"luminance", figure(*p.ssimLuminance)},
                {"r", optionalFigure(p.ssimR)},
                {"g", optionalFigure(p.ssimG)},
                {"b", optionalFigure(p.ssimB)}};
    return {{"ssim", ssim}, {"flip", figure(p.flip)}};
}

json verdictJson(const Verdict& v) {
    return {{"pass", v.pass},
            {"judged_pixels", v.judged},
            {"over_bound", v.overBound},
            {"edge_ambiguous_over", v.ambiguousOver},
            {"worst_ratio", figure(v.worstRatio)},
            {"worst", pixel(v.worstX, v.worstY)},
            {"beyond_layers", v.beyond},
            {"beyond_max_abs", figure(v.beyondMaxAbs)}};
}

json strategyJson(const StrategyResult& s) {
    json frames = json::array();
    for (const StrategyFrame& f : s.frames) {
        json j = perceptualJson(f.perceptual);
        j["frame"] = f.frame;
        j["error"] = errorJson(f.error);
        j["verdict"] = verdictJson(f.verdict);
        j["ms"] = figure(f.ms);
        j["x_ref"] = figure(f.referenceMs > 0 ? f.ms / f.referenceMs : 0.0);
        j["bytes_per_pixel"] = figure(f.bytesPerPixel);
        j["strategy_buffer_bytes"] = f.strategyBufferBytes;
        j["files"] = f.files;
        j["stats"] = f.stats;
        frames.push_back(std::move(j));
    }
    return {{"id", s.id},
            {"class", guaranteeName(s.guarantee)},
            {"tolerance_class",
             {{"kind", toleranceKindName(s.guarantee.kind)},
              {"layers", s.guarantee.layers},
              {"saturation", figure(s.guarantee.saturation)}}},
            {"options", s.options},
            {"result", resultWord(s.guarantee.kind, s.pass)},
            {"pass", s.pass},
            {"popping", {{"max", figure(s.popping.max)}, {"mean", figure(s.popping.mean)}}},
            {"reproduce", s.reproduce},
            {"frames", std::move(frames)}};
}

json thresholdsJson(const CompareThresholds& t) {
    return {{"fail", figure(t.fail)},
            {"fail_percent", figure(t.failPercent)},
            {"warn", optionalFigure(t.warn)},
            {"warn_percent", figure(t.warnPercent)},
            {"hard_fail", optionalFigure(t.hardFail)}};
}

json imageJson(const ImageResult& r) {
    json error = errorJson(r.error);
    error["raw_max_abs"] = figure(r.error.rawMaxAbs);
    error["quantized"] = r.error.quantized;
    error["pixels_over_tolerance"] = r.error.pixelsOverTolerance;
    error["share_over_tolerance"] = figure(r.error.shareOverTolerance);
    error["excluded"] = r.error.excluded;
    error["excluded_over"] = r.error.excludedOver;
    error["worst_counted"] = pixel(r.error.worstCountedX, r.error.worstCountedY);
    json lists = nullptr;
    if (r.lists) {
        static const char* const kMatching[] = {"draw_and_primitive", "object_and_primitive",
                                                "count_only"};
        lists = {{"matching", kMatching[int(r.lists->matching)]},
                 {"pixels_differing", r.lists->pixelsDiffering},
                 {"excluded_differing", r.lists->excludedDiffering},
                 {"missing", r.lists->missing},
                 {"extra", r.lists->extra},
                 {"misordered", r.lists->misordered},
                 {"first", pixel(r.lists->firstX, r.lists->firstY)}};
    }
    json j = perceptualJson(r.perceptual);
    j["name"] = r.name;
    j["frame"] = r.frame;
    j["file"] = r.file;
    j["encoding"] = r.encoding;
    j["thresholds"] = thresholdsJson(r.thresholds);
    j["error"] = std::move(error);
    j["lists"] = std::move(lists);
    j["files"] = r.files;
    j["pass"] = r.pass;
    j["result"] = r.pass ? "pass" : "fail";
    return j;
}

std::string csvFigure(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return strprintf("%.17g", v);
}

std::string csvFigure(const std::optional<double>& v) {
    return v ? csvFigure(*v) : "";
}

// A field quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csvField(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

}  // namespace

std::vector<ClassTally> classTallies(const ValidateResults& r) {
    std::vector<ClassTally> t;
    for (const StrategyResult& s : r.strategies)
        t.push_back({s.guarantee.kind, guaranteeName(s.guarantee), s.pass});
    return t;
}

std::string_view resultWord(ToleranceClass kind, bool pass) {
    if (!pass) return "fail";
    return kind == ToleranceClass::Approximate ? "reported" : "pass";
}

json figureJson(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
}

double figureValue(const json& v) {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
        const std::string& s = v.get_ref<const std::string&>();
        if (s == "inf") return INFINITY;
        if (s == "-inf") return -INFINITY;
        if (s == "nan") return NAN;
    }
    throw InputError("a figure is a number, \"inf\", \"-inf\" or \"nan\", not " + v.dump());
}

std::string_view toleranceKindName(ToleranceClass kind) {
    switch (kind) {
    case ToleranceClass::Exact: return "exact";
    case ToleranceClass::ExactWithinLayers: return "exact_within_layers";
    case ToleranceClass::Bounded: return "bounded";
    case ToleranceClass::Approximate: break;
    }
    return "approximate";
}

ToleranceClass toleranceKindNamed(std::string_view name) {
    for (const ToleranceClass k : {ToleranceClass::Exact, ToleranceClass::ExactWithinLayers,
                                   ToleranceClass::Bounded, ToleranceClass::Approximate})
        if (toleranceKindName(k) == name) return k;
    throw std::invalid_argument("unknown tolerance class '" + std::string(name) + "'");
}

Popping popping(std::span<const double> meanAbs) {
    Popping p;
    double sum = 0;
    for (std::size_t f = 1; f < meanAbs.size(); ++f) {
        const double change = std::abs(meanAbs[f] - meanAbs[f - 1]);
        p.max = std::max(p.max, change);
        sum += change;
    }
    p.mean = meanAbs.size() > 1 ? sum / double(meanAbs.size() - 1) : 0.0;
    return p;
}

json classesJson(std::span<const ClassTally> tallies) {
    std::map<std::pair<ToleranceClass, std::string>, std::pair<int, int>> byClass;
    for (const ClassTally& t : tallies) {
        auto& [count, passed] = byClass[{t.kind, t.name}];
        ++count;
        passed += t.pass;
    }
    json classes = json::array();
    for (const auto& [key, counts] : byClass)
        classes.push_back({{"class", key.second},
                           {"kind", toleranceKindName(key.first)},
                           {"strategies", counts.first},
                           {"passed", counts.second}});
    return classes;
}

json resultsJson(const ValidateResults& r) {
    json truth = json::array();
    for (const TruthFrame& t : r.truth)
        truth.push_back({{"frame", t.frame},
                         {"ms", figure(t.ms)},
                         {"edge_ambiguous_pixels", t.edgeAmbiguousPixels},
                         {"max_depth_complexity", t.maxDepthComplexity},
                         {"files", t.files},
                         {"stats", t.stats}});
    json strategies = json::array(), images = json::array();
    for (const StrategyResult& s : r.strategies) strategies.push_back(strategyJson(s));
    for (const ImageResult& i : r.images) images.push_back(imageJson(i));
    return {{"schema", "oitref-results"},
            {"schema_version", kResultsSchemaVersion},
            {"command", r.command},
            {"build", buildJson()},
            {"scene",
             {{"spec", r.scene},
              {"width", r.width},
              {"height", r.height},
              {"frames", r.frames},
              {"first_frame", r.firstFrame}}},
            {"options", r.options},
            {"out", r.out ? json(*r.out) : json(nullptr)},
            {"truth", std::move(truth)},
            {"strategies", std::move(strategies)},
            {"images", std::move(images)},
            {"classes", classesJson(classTallies(r))},
            {"pass", r.pass},
            {"exit_code", r.exitCode}};
}

std::string resultsCsv(const ValidateResults& r) {
    std::string csv = "scene,kind,id,frame,class,result,max_abs,mean_abs,rmse,psnr,share_over_8bit,"
                      "over_bound,worst_ratio,ssim_luminance,ssim_r,ssim_g,ssim_b,flip,ms,x_ref,"
                      "bytes_per_pixel,strategy_buffer_bytes\n";
    const std::string scene = csvField(r.scene);
    for (const StrategyResult& s : r.strategies)
        for (const StrategyFrame& f : s.frames) {
            const PerceptualScores& p = f.perceptual;
            const bool judged = s.guarantee.kind != ToleranceClass::Approximate;
            csv += strprintf(
                "%s,strategy,%s,%d,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%llu\n",
                scene.c_str(), csvField(s.id).c_str(), f.frame,
                csvField(guaranteeName(s.guarantee)).c_str(),
                std::string(resultWord(s.guarantee.kind, f.verdict.pass)).c_str(),
                csvFigure(f.error.maxAbs).c_str(), csvFigure(f.error.meanAbs).c_str(),
                csvFigure(f.error.rmse).c_str(), csvFigure(f.error.psnr).c_str(),
                csvFigure(f.error.shareOver8Bit).c_str(),
                judged ? std::to_string(f.verdict.overBound).c_str() : "",
                judged ? csvFigure(f.verdict.worstRatio).c_str() : "",
                csvFigure(p.ssimLuminance).c_str(), csvFigure(p.ssimR).c_str(),
                csvFigure(p.ssimG).c_str(), csvFigure(p.ssimB).c_str(), csvFigure(p.flip).c_str(),
                csvFigure(f.ms).c_str(),
                csvFigure(f.referenceMs > 0 ? f.ms / f.referenceMs : 0.0).c_str(),
                csvFigure(f.bytesPerPixel).c_str(), (unsigned long long)f.strategyBufferBytes);
        }
    for (const ImageResult& i : r.images) {
        const PerceptualScores& p = i.perceptual;
        csv +=
            strprintf("%s,image,%s,%d,image,%s,%s,%s,%s,%s,%s,,,%s,%s,%s,%s,%s,,,,\n",
                      scene.c_str(), csvField(i.name).c_str(), i.frame, i.pass ? "pass" : "fail",
                      csvFigure(i.error.maxAbs).c_str(), csvFigure(i.error.meanAbs).c_str(),
                      csvFigure(i.error.rmse).c_str(), csvFigure(i.error.psnr).c_str(),
                      csvFigure(i.error.shareOver8Bit).c_str(), csvFigure(p.ssimLuminance).c_str(),
                      csvFigure(p.ssimR).c_str(), csvFigure(p.ssimG).c_str(),
                      csvFigure(p.ssimB).c_str(), csvFigure(p.flip).c_str());
    }
    return csv;
}

}  // namespace oitref
