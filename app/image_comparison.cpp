// Image comparison (image_comparison.h): the per-channel errors between two images (each value
// against the interval the other's encoding stands for), their figures, the idiff-style verdict,
// the heat map and the printed figures.
#include "image_comparison.h"

#include "exit_status.h"
#include "heat_map.h"
#include "printf.h"
#include "raster/image.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <vector>

namespace oitref {

namespace fs = std::filesystem;

namespace {

// One side of a comparison: each value and the interval [low, high] it stands for.
struct Side {
    int width = 0, height = 0;
    std::span<const glm::vec4> value, low, high;
    bool hasAlpha = true;
};

Side sideOf(const Image& image) {
    return {image.width, image.height, image.color, image.color, image.color, true};
}

Side sideOf(const ForeignImage& image) {
    return {image.width, image.height, image.value, image.low, image.high, image.hasAlpha};
}

// How far apart two values are when each may be anywhere in its interval: 0 when the
// intervals meet. Equal values (infinities included) are 0 apart, a NaN against a number
// infinitely.
float distance(float av, float alo, float ahi, float bv, float blo, float bhi) {
    if (av == bv || (std::isnan(av) && std::isnan(bv))) return 0.0f;
    if (std::isnan(av) || std::isnan(bv)) return std::numeric_limits<float>::infinity();
    // An end at infinity on both sides (an infinite value against a top code) meets: inf - inf
    // is NaN, and fmax drops it.
    return std::fmax(0.0f, std::fmax(alo - bhi, blo - ahi));
}

ImageComparison compareSides(const Side& A, const Side& B, const CompareThresholds& t,
                             std::span<const std::uint8_t> exclude,
                             const std::optional<fs::path>& heatMap) {
    if (A.width != B.width || A.height != B.height)
        throw InputError(
            strprintf("images of %dx%d and %dx%d", A.width, A.height, B.width, B.height));
    ImageComparison c;
    c.width = A.width;
    c.height = A.height;
    c.channels = A.hasAlpha && B.hasAlpha ? 4 : 3;
    const std::size_t n = A.value.size();
    std::vector<float> perPixel(n);
    double sum = 0, sumSq = 0;
    float worst = -1.0f, worstCounted = 0.0f;
    std::uint64_t over8Bit = 0;
    for (std::size_t i = 0; i < n; ++i) {
        float e = 0.0f;
        for (int k = 0; k < c.channels; ++k) {
            const float d = distance(A.value[i][k], A.low[i][k], A.high[i][k], B.value[i][k],
                                     B.low[i][k], B.high[i][k]);
            sum += d;
            sumSq += double(d) * d;
            e = std::max(e, d);
            const float raw =
                A.value[i][k] == B.value[i][k] ? 0.0f : std::abs(A.value[i][k] - B.value[i][k]);
            c.rawMaxAbs = std::max(c.rawMaxAbs, std::isnan(raw) ? double(INFINITY) : double(raw));
        }
        perPixel[i] = e;
        if (e > worst) {
            worst = e;
            c.worstX = int(i % std::size_t(c.width));
            c.worstY = int(i / std::size_t(c.width));
        }
        over8Bit += e > 1.0f / 255.0f;
        const bool excluded = !exclude.empty() && exclude[i];
        if (excluded) {
            ++c.excluded;
            c.excludedOver += e > t.fail;
            continue;
        }
        c.pixelsOverWarn += t.warn && e > *t.warn;
        c.pixelsOverHardFail += t.hardFail && e > *t.hardFail;
        if (!(e > t.fail)) continue;
        ++c.pixelsOverTolerance;
        if (e > worstCounted) {
            worstCounted = e;
            c.worstCountedX = int(i % std::size_t(c.width));
            c.worstCountedY = int(i / std::size_t(c.width));
        }
    }
    const double values = double(n) * c.channels;
    c.maxAbs = std::max(0.0f, worst);
    c.meanAbs = sum / values;
    c.rmse = std::sqrt(sumSq / values);
    c.psnr = 20.0 * std::log10(1.0 / c.rmse);
    const double judged = double(n - c.excluded);
    c.shareOverTolerance = judged > 0 ? double(c.pixelsOverTolerance) / judged : 0.0;
    c.shareOver8Bit = double(over8Bit) / double(n);
    c.pass = c.shareOverTolerance * 100.0 <= t.failPercent && c.pixelsOverHardFail == 0;
    c.warning = judged > 0 && 100.0 * double(c.pixelsOverWarn) / judged > t.warnPercent;
    const std::size_t w = c.worstX + std::size_t(c.worstY) * c.width;
    c.worstA = A.value[w];
    c.worstB = B.value[w];
    if (heatMap) writeHeatMapPng(*heatMap, c.width, c.height, perPixel, float(c.maxAbs));
    return c;
}

}  // namespace

ImageComparison compareImages(const Image& a, const Image& b, double tolerance,
                              std::span<const std::uint8_t> exclude,
                              const std::optional<fs::path>& heatMap) {
    CompareThresholds t;
    t.fail = tolerance;
    return compareSides(sideOf(a), sideOf(b), t, exclude, heatMap);
}

ImageComparison compareImages(const ForeignImage& a, const Image& b, const CompareThresholds& t,
                              std::span<const std::uint8_t> exclude,
                              const std::optional<fs::path>& heatMap) {
    if (a.width != b.width || a.height != b.height)
        throw InputError(strprintf("%s is %dx%d but the reference is %dx%d", a.file.c_str(),
                                   a.width, a.height, b.width, b.height));
    ImageComparison c = compareSides(sideOf(a), sideOf(b), t, exclude, heatMap);
    c.quantized = a.quantized;
    return c;
}

ImageComparison compareFiles(const ForeignImage& A, const ForeignImage& B,
                             const CompareThresholds& t, const std::optional<fs::path>& heatMap) {
    if (A.width != B.width || A.height != B.height)
        throw InputError(strprintf("%s is %dx%d but %s is %dx%d", A.file.c_str(), A.width, A.height,
                                   B.file.c_str(), B.width, B.height));
    std::vector<std::uint8_t> exclude = B.edgeAmbiguous.empty() ? A.edgeAmbiguous : B.edgeAmbiguous;
    if (!A.edgeAmbiguous.empty() && !B.edgeAmbiguous.empty())
        for (std::size_t i = 0; i < exclude.size(); ++i) exclude[i] |= A.edgeAmbiguous[i];
    ImageComparison c = compareSides(sideOf(A), sideOf(B), t, exclude, heatMap);
    c.quantized = A.quantized || B.quantized;
    return c;
}

ImageComparison compareImageFiles(const fs::path& a, const fs::path& b, const CompareThresholds& t,
                                  const ForeignImageOptions& aOptions,
                                  const std::optional<fs::path>& heatMap) {
    return compareFiles(readForeignImage(a, aOptions), readForeignImage(b), t, heatMap);
}

void checkThresholds(const CompareThresholds& t) {
    const CompareThresholds d;
    for (const double x : {t.fail, t.warn.value_or(d.fail), t.hardFail.value_or(d.fail)})
        if (!(std::isfinite(x) && x >= 0))
            throw InputError(strprintf("threshold %g: expected a finite number >= 0", x));
    for (const double p : {t.failPercent, t.warnPercent})
        if (!(p >= 0 && p <= 100))
            throw InputError(strprintf("percentage %g: expected a number in [0, 100]", p));
}

void printComparison(const ImageComparison& c, const CompareThresholds& t, std::ostream& out) {
    const auto v = [&](const glm::vec4& p) {
        return c.channels == 4
                   ? strprintf("(%.7g, %.7g, %.7g, %.7g)", double(p.r), double(p.g), double(p.b),
                               double(p.a))
                   : strprintf("(%.7g, %.7g, %.7g)", double(p.r), double(p.g), double(p.b));
    };
    out << strprintf("max abs error   %.6e at (%d, %d): %s vs %s\n", c.maxAbs, c.worstX, c.worstY,
                     v(c.worstA).c_str(), v(c.worstB).c_str());
    out << strprintf("mean abs error  %.6e\nRMSE            %.6e\nPSNR            %.2f dB\n",
                     c.meanAbs, c.rmse, c.psnr);
    if (c.quantized)
        out << strprintf("quantization    errors within the step of a stored code count 0; the "
                         "decoded values' max abs error is %.6e\n",
                         c.rawMaxAbs);
    out << strprintf("over %.1e     %llu pixels (%.4f %%)", t.fail,
                     (unsigned long long)c.pixelsOverTolerance, 100.0 * c.shareOverTolerance);
    if (c.excluded > 0)
        out << strprintf("; %llu edge-ambiguous pixels excluded, %llu of them over",
                         (unsigned long long)c.excluded, (unsigned long long)c.excludedOver);
    out << "\n";
    out << strprintf("over 1/255      %.4f %% of the pixels\n", 100.0 * c.shareOver8Bit);
    if (c.warning)
        out << strprintf("WARNING         %llu pixels (more than %g %%) over %.3e\n",
                         (unsigned long long)c.pixelsOverWarn, t.warnPercent, *t.warn);
    if (c.pixelsOverHardFail > 0)
        out << strprintf("hard failure    %llu pixels over %.3e\n",
                         (unsigned long long)c.pixelsOverHardFail, *t.hardFail);
    out << strprintf("%s            at most %g %% of the pixels may be over %.3e%s\n",
                     c.pass ? "PASS" : "FAIL", t.failPercent, t.fail,
                     t.hardFail ? strprintf(", none over %.3e", *t.hardFail).c_str() : "");
}

}  // namespace oitref
