// Images made elsewhere for validate --image (outside_image.h): read flat or deep, compared with
// the truth's image and, for a deep one, its surface lists.
#include "outside_image.h"

#include "deep_compare.h"
#include "exit_status.h"
#include "printf.h"
#include "validate_tables.h"

#include "raster/executor.h"
#include "reference/reference_renderer.h"
#include "scenes/scene.h"

#include <ostream>

namespace oitref {

namespace {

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

}  // namespace

std::vector<OutsideImage> readOutsideImages(const std::vector<std::filesystem::path>& files,
                                            const ForeignImageOptions& input) {
    std::vector<OutsideImage> images;
    for (const std::filesystem::path& file : files) {
        for (const OutsideImage& earlier : images)
            if (earlier.flat.file.filename() == file.filename())
                throw InputError("--image " + file.string() + " and " + earlier.flat.file.string() +
                                 " have the same name: their rows and heat maps would be one; "
                                 "rename one");
        images.push_back(readOutsideImage(file, input));
    }
    return images;
}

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

}  // namespace oitref
