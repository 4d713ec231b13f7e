// The tables `oitref validate` prints (validate_tables.h): the strategies' rows, the verdict by
// class and the temporal-stability table.
#include "validate_tables.h"

#include "printf.h"

#include "reference/reference_renderer.h"
#include "scenes/scene.h"

#include <algorithm>
#include <ostream>

namespace oitref {

namespace {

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

}  // namespace

void printTableHead(const std::string& sceneName, const Scene& scene, int threads,
                    const ReferenceStats& reference, std::ostream& out) {
    out << strprintf("scene %s, %dx%d, %d threads: reference %.2f ms, %llu edge-ambiguous pixels "
                     "(a boundary edge within a sub-pixel of the centre: a GPU may differ there, "
                     "oitref's strategies may not)\n",
                     sceneName.c_str(), scene.camera.width, scene.camera.height, threads,
                     reference.totalMs, (unsigned long long)reference.edgeAmbiguousPixels);
    out << strprintf("%-20s %-11s %10s %10s %10s %7s %9s %10s %9s %7s %8s %7s %7s  %s\n",
                     "strategy", "class", "max abs", "mean abs", "RMSE", "PSNR", "% >1/255",
                     "over bound", "ms", "x ref", "B/pixel", "SSIM", "FLIP", "result");
}

std::string ssimText(const PerceptualScores& p) {
    return p.ssimLuminance ? strprintf("%.4f", *p.ssimLuminance) : "-";
}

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

}  // namespace oitref
