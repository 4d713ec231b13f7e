// `oitref compare` (compare_command.h): the output path checked, the two images read and compared
// (image_comparison.h), their encodings, figures and verdict printed.
#include "compare_command.h"

#include "atomic_file.h"
#include "exit_status.h"
#include "printf.h"

#include "scenes/input_file.h"

#include <ostream>

namespace oitref {

namespace fs = std::filesystem;

int runCompare(const CompareCommandOptions& o, std::ostream& out) {
    checkThresholds(o.thresholds);
    if (o.diff) {
        std::error_code ec;
        const fs::path folder = fs::absolute(*o.diff).parent_path();
        if (!fs::is_directory(folder, ec))
            throw InputError("--diff " + o.diff->string() + ": no folder " + folder.string());
        for (const fs::path& input : {o.a, o.b})
            if (sameFile(*o.diff, input) || normalPath(*o.diff) == normalPath(input))
                throw InputError("--diff " + o.diff->string() + " is one of the images compared");
    }
    // The sizes first, from the headers: two images that cannot be compared are not read.
    const auto [aw, ah] = foreignImageSize(o.a);
    const auto [bw, bh] = foreignImageSize(o.b);
    if (aw != bw || ah != bh)
        throw InputError(
            strprintf("%s is %dx%d but %s is %dx%d", o.a.c_str(), aw, ah, o.b.c_str(), bw, bh));
    const ForeignImage A = readForeignImage(o.a, o.input), B = readForeignImage(o.b);
    const ImageComparison c = compareFiles(A, B, o.thresholds, o.diff);
    out << strprintf("%dx%d, %s\n", c.width, c.height,
                     c.channels == 4 ? "RGBA" : "RGB: an image has no alpha, colour only");
    out << strprintf("A %s: %s\nB %s: %s\n", o.a.c_str(), A.encoding.c_str(), o.b.c_str(),
                     B.encoding.c_str());
    printComparison(c, o.thresholds, out);
    if (o.diff)
        out << strprintf("heat map        %s (black 0 to yellow %.3e, inferno)\n",
                         fs::absolute(*o.diff).c_str(), c.maxAbs);
    return c.pass ? 0 : 3;
}

}  // namespace oitref
