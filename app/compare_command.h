// `oitref compare A.exr B.exr`: error figures between two images' RGBA, the worst pixel, and
// optionally an error heat map.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>

namespace oitref {

struct ImageComparison {
    int width = 0, height = 0;
    double maxAbs = 0, meanAbs = 0, rmse = 0, psnr = 0;  // over the R, G, B, A values
    std::uint64_t pixelsOverTolerance = 0;               // pixels with some channel off by more
    double shareOverTolerance = 0;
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
// error (scaled to the maximum) when `heatMap` is given.
ImageComparison compareImages(const Image& a, const Image& b, double tolerance,
                              std::span<const std::uint8_t> exclude = {},
                              const std::optional<std::filesystem::path>& heatMap = {});

// Throws InputError when a file cannot be read or the sizes differ. Writes the heat map of
// the per-pixel maximum channel error (scaled to the maximum) when `heatMap` is given.
ImageComparison compareImageFiles(const std::filesystem::path& a, const std::filesystem::path& b,
                                  double tolerance,
                                  const std::optional<std::filesystem::path>& heatMap = {});

struct CompareCommandOptions {
    std::filesystem::path a, b;
    double tolerance = 1e-5;
    std::optional<std::filesystem::path> diff;
};

// Exit code: 0 when no pixel is over the tolerance, 3 when some are (after printing the
// figures).
int runCompare(const CompareCommandOptions& options, std::ostream& out);

}  // namespace oitref
