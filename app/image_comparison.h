// Comparing an image under test with a reference: the error figures, the worst pixel, pass/fail
// thresholds in the style of OpenImageIO's idiff, and optionally an error heat map. Either image
// may come from another program (app/foreign_image.h). `oitref compare` (compare_command.h),
// validate and the tests compare with it.
#pragma once

#include "foreign_image.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>

namespace oitref {

// When a comparison passes, as idiff decides: at most failPercent % of the pixels (those not
// excluded) have a channel off by more than `fail`, and none by more than `hardFail`; it warns
// when more than warnPercent % are off by more than `warn` (without failing: idiff's warning).
struct CompareThresholds {
    double fail = 1e-5;
    double failPercent = 0;
    std::optional<double> warn;
    double warnPercent = 0;
    std::optional<double> hardFail;
};

// Fails pixels off by more than 1/255: what an 8-bit image can show (validate --image).
inline CompareThresholds visibleThresholds() {
    CompareThresholds t;
    t.fail = 1.0 / 255.0;
    return t;
}

struct ImageComparison {
    int width = 0, height = 0;
    int channels = 4;  // 3 when an image has no alpha: colour only
    // Over the compared values. A value of an image with quantized data (8-bit, half) counts
    // as off only by its distance to the step its code stands for (foreign_image.h), so an
    // 8-bit file of the exact answer is off by 0.
    double maxAbs = 0, meanAbs = 0, rmse = 0, psnr = 0;
    double rawMaxAbs = 0;  // of the decoded values, the steps not taken into account
    bool quantized = false;
    std::uint64_t pixelsOverTolerance = 0;  // pixels with some channel off by more than `fail`
    double shareOverTolerance = 0;          // of the pixels not excluded
    std::uint64_t excludedOver = 0;         // excluded (edge-ambiguous) pixels over `fail`
    std::uint64_t excluded = 0;             // pixels excluded
    std::uint64_t pixelsOverWarn = 0, pixelsOverHardFail = 0;
    bool pass = true, warning = false;
    // Share of pixels with some channel off by more than 1/255: visible in an 8-bit image.
    // Every pixel counts, edge-ambiguous ones included (they are in the mean and RMSE too).
    double shareOver8Bit = 0;
    int worstX = 0, worstY = 0;  // the largest error of any pixel
    // The largest error among the pixels counted in pixelsOverTolerance (-1 when none is).
    int worstCountedX = -1, worstCountedY = -1;
    glm::vec4 worstA{0.0f}, worstB{0.0f};
};

struct Image;  // raster/image.h

// Compares two images of the same size; pixels marked in `exclude` (if given) still enter the
// figures but not pixelsOverTolerance. Writes the heat map of the per-pixel maximum channel
// error (scaled to the maximum) when `heatMap` is given. Throws InputError when sizes differ.
ImageComparison compareImages(const Image& a, const Image& b, double tolerance,
                              std::span<const std::uint8_t> exclude = {},
                              const std::optional<std::filesystem::path>& heatMap = {});

// The same for an image read from a file against one of oitref's, judged by `thresholds`;
// `exclude` is usually the reference's edge-ambiguous mask.
ImageComparison compareImages(const ForeignImage& a, const Image& b,
                              const CompareThresholds& thresholds,
                              std::span<const std::uint8_t> exclude = {},
                              const std::optional<std::filesystem::path>& heatMap = {});

// Two files; the edge-ambiguous channel of either (the reference's) is excluded. Throws
// SceneError or InputError when a file cannot be read (readForeignImage), InputError when the
// sizes differ.
ImageComparison compareImageFiles(const std::filesystem::path& a, const std::filesystem::path& b,
                                  const CompareThresholds& thresholds,
                                  const ForeignImageOptions& aOptions = {},
                                  const std::optional<std::filesystem::path>& heatMap = {});

// Two images read from files; the edge-ambiguous channel of either (the reference's) excluded.
// Throws InputError when the sizes differ. compareImageFiles reads and compares; runCompare
// reads the images itself, to print their encodings too.
ImageComparison compareFiles(const ForeignImage& a, const ForeignImage& b,
                             const CompareThresholds& thresholds,
                             const std::optional<std::filesystem::path>& heatMap);

// Throws InputError for a threshold that is not finite and >= 0 or a percentage outside [0, 100].
void checkThresholds(const CompareThresholds& thresholds);

// The figures and verdict lines runCompare prints, for validate --image too.
void printComparison(const ImageComparison& c, const CompareThresholds& thresholds,
                     std::ostream& out);

}  // namespace oitref
