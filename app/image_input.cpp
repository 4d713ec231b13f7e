// The checked opening of an image file (image_input.h).
#include "image_input.h"

#include "printf.h"
#include "render_command.h"

#include "raster/limits.h"

namespace oitref {

std::unique_ptr<OIIO::ImageInput> openImage(const std::filesystem::path& file,
                                            const OIIO::ImageSpec* hint) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw InputError(file.string() + ": no such image file");
    auto in = OIIO::ImageInput::open(file.string(), hint);
    if (!in)
        throw InputError(file.string() +
                         ": cannot read it as an image: " + oneLine(OIIO::geterror()));
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width < 1 || spec.height < 1 || spec.width > limits::kMaxViewport ||
        spec.height > limits::kMaxViewport || spec.depth > 1)
        throw InputError(strprintf("%s: %dx%d is outside the 1..%d of oitref's images",
                                   file.c_str(), spec.width, spec.height, limits::kMaxViewport));
    return in;
}

}  // namespace oitref
