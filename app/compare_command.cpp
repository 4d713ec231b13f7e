// `oitref compare` through OpenImageIO: error figures, pixels over the tolerance, the worst pixel,
// the heat map and the printed report (compare_command.h).
#include "compare_command.h"

#include "image_io.h"
#include "printf.h"
#include "raster/image.h"
#include "render_command.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cmath>
#include <ostream>
#include <vector>

namespace oitref {

namespace fs = std::filesystem;

namespace {

OIIO::ImageBuf readRgba(const fs::path& file) {
    if (!fs::is_regular_file(file)) throw InputError(file.string() + ": no such image file");
    OIIO::ImageBuf buf(file.string());
    // RGBA only: the images may carry different AOV channels (the reference's edgeAmbiguous).
    if (!buf.read(0, 0, 0, 4, true, OIIO::TypeDesc::FLOAT) || buf.nchannels() != 4)
        throw InputError(file.string() + ": cannot read it as an RGBA image" +
                         (buf.has_error() ? ": " + buf.geterror() : std::string()));
    return buf;
}

glm::vec4 pixelAt(const OIIO::ImageBuf& buf, int x, int y) {
    float p[4];
    buf.getpixel(x, y, 0, p, 4);
    return {p[0], p[1], p[2], p[3]};
}

// The figures of two RGBA float buffers of equal size (see compareImages).
ImageComparison compareBuffers(const OIIO::ImageBuf& A, const OIIO::ImageBuf& B, double tolerance,
                               std::span<const std::uint8_t> exclude,
                               const std::optional<fs::path>& heatMap) {
    const OIIO::ROI rgba(0, A.spec().width, 0, A.spec().height, 0, 1, 0, 4);
    // (CompareResults::error is also set when values differ beyond the threshold, so it is not
    // an error here.)
    const auto r = OIIO::ImageBufAlgo::compare(A, B, float(tolerance), float(tolerance), rgba);
    ImageComparison c;
    c.width = A.spec().width;
    c.height = A.spec().height;
    c.maxAbs = r.maxerror;
    c.meanAbs = r.meanerror;
    c.rmse = r.rms_error;
    c.psnr = r.PSNR;
    c.worstX = r.maxx;
    c.worstY = r.maxy;
    c.worstA = pixelAt(A, r.maxx, r.maxy);
    c.worstB = pixelAt(B, r.maxx, r.maxy);
    // Per-pixel maximum channel error: counts the pixels over the tolerance, and is the heat map.
    const OIIO::ImageBuf perPixel =
        OIIO::ImageBufAlgo::maxchan(OIIO::ImageBufAlgo::absdiff(A, B, rgba));
    std::vector<float> errors(std::size_t(c.width) * c.height);
    perPixel.get_pixels(perPixel.roi(), OIIO::TypeDesc::FLOAT, errors.data());
    float worstCounted = 0.0f;
    for (std::size_t i = 0; i < errors.size(); ++i) {
        if (!(errors[i] > tolerance) || (!exclude.empty() && exclude[i])) continue;
        ++c.pixelsOverTolerance;
        if (errors[i] > worstCounted) {
            worstCounted = errors[i];
            c.worstCountedX = int(i % std::size_t(c.width));
            c.worstCountedY = int(i / std::size_t(c.width));
        }
    }
    c.shareOverTolerance = double(c.pixelsOverTolerance) / double(errors.size());
    std::uint64_t over8Bit = 0;
    for (const float e : errors) over8Bit += e > 1.0f / 255.0f;
    c.shareOver8Bit = double(over8Bit) / double(errors.size());
    if (heatMap) writeHeatMapPng(*heatMap, c.width, c.height, errors, float(c.maxAbs));
    return c;
}

OIIO::ImageBuf toImageBuf(const Image& image) {
    OIIO::ImageBuf buf(OIIO::ImageSpec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT));
    buf.set_pixels(buf.roi(), OIIO::TypeDesc::FLOAT, image.color.data());
    return buf;
}

}  // namespace

ImageComparison compareImages(const Image& a, const Image& b, double tolerance,
                              std::span<const std::uint8_t> exclude,
                              const std::optional<fs::path>& heatMap) {
    if (a.width != b.width || a.height != b.height)
        throw InputError(
            strprintf("images of %dx%d and %dx%d", a.width, a.height, b.width, b.height));
    return compareBuffers(toImageBuf(a), toImageBuf(b), tolerance, exclude, heatMap);
}

ImageComparison compareImageFiles(const fs::path& a, const fs::path& b, double tolerance,
                                  const std::optional<fs::path>& heatMap) {
    const OIIO::ImageBuf A = readRgba(a), B = readRgba(b);
    if (A.spec().width != B.spec().width || A.spec().height != B.spec().height)
        throw InputError(strprintf("%s is %dx%d but %s is %dx%d", a.c_str(), A.spec().width,
                                   A.spec().height, b.c_str(), B.spec().width, B.spec().height));
    return compareBuffers(A, B, tolerance, {}, heatMap);
}

int runCompare(const CompareCommandOptions& o, std::ostream& out) {
    const ImageComparison c = compareImageFiles(o.a, o.b, o.tolerance, o.diff);
    const auto v = [](const glm::vec4& p) {
        return strprintf("(%.7g, %.7g, %.7g, %.7g)", double(p.r), double(p.g), double(p.b),
                         double(p.a));
    };
    out << strprintf("%dx%d, RGBA\n", c.width, c.height);
    out << strprintf("max abs error   %.6e at (%d, %d): %s vs %s\n", c.maxAbs, c.worstX, c.worstY,
                     v(c.worstA).c_str(), v(c.worstB).c_str());
    out << strprintf("mean abs error  %.6e\nRMSE            %.6e\nPSNR            %.2f dB\n",
                     c.meanAbs, c.rmse, c.psnr);
    out << strprintf("over %.1e     %llu pixels (%.4f %%)\n", o.tolerance,
                     (unsigned long long)c.pixelsOverTolerance, 100.0 * c.shareOverTolerance);
    out << strprintf("over 1/255      %.4f %% of the pixels\n", 100.0 * c.shareOver8Bit);
    if (o.diff)
        out << strprintf("heat map        %s (black 0 to yellow %.3e, inferno)\n",
                         fs::absolute(*o.diff).c_str(), c.maxAbs);
    return c.pixelsOverTolerance == 0 ? 0 : 3;
}

}  // namespace oitref
