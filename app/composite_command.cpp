// `oitref composite` (composite_command.h): read, composite, write atomically.
#include "composite_command.h"

#include "atomic_file.h"
#include "deep_image.h"
#include "exit_status.h"
#include "image_io.h"
#include "printf.h"

#include "scenes/input_file.h"

#include <ostream>

namespace oitref {

int runComposite(const CompositeCommandOptions& o, std::ostream& out) {
    if (o.out.extension() != ".exr")
        throw InputError("--out " + o.out.string() + ": the composite is written as EXR (.exr)");
    std::error_code ec;
    const std::filesystem::path folder = std::filesystem::absolute(o.out).parent_path();
    if (!std::filesystem::is_directory(folder, ec))
        throw InputError("--out " + o.out.string() + ": no folder " + folder.string());
    if (sameFile(o.out, o.in) || normalPath(o.out) == normalPath(o.in))
        throw InputError("--out " + o.out.string() +
                         " is the deep image composited: oitref never "
                         "writes over a file it reads");
    const DeepImage deep = readDeepExr(o.in);
    const Image flat = compositeDeep(deep);
    writeExr(o.out, {flat});
    out << strprintf("composited %zu samples of %dx%d pixels into %s\n", deep.samples.size(),
                     deep.width, deep.height, o.out.c_str());
    return 0;
}

}  // namespace oitref
