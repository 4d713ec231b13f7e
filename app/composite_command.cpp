// `oitref composite` (composite_command.h): read, composite, write atomically.
#include "composite_command.h"

#include "deep_image.h"
#include "image_io.h"
#include "printf.h"

#include <ostream>

namespace oitref {

int runComposite(const CompositeCommandOptions& o, std::ostream& out) {
    const DeepImage deep = readDeepExr(o.in);
    const Image flat = compositeDeep(deep);
    writeExr(o.out, {flat});
    out << strprintf("composited %zu samples of %dx%d pixels into %s\n", deep.samples.size(),
                     deep.width, deep.height, o.out.c_str());
    return 0;
}

}  // namespace oitref
