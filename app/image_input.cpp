// The checked opening of an image file (image_input.h).
#include "image_input.h"

#include "exit_status.h"
#include "printf.h"

#include "raster/limits.h"
#include "scenes/input_file.h"
#include "scenes/scene_error.h"

namespace oitref {

const char* imageFormatOf(std::string_view b) {
    // The signatures of the formats' specifications: OpenEXR's magic number 20000630, PNG's
    // eight bytes, JPEG's SOI marker and the next marker's FF, TIFF's byte order and 42 (or
    // BigTIFF's 43).
    if (b.starts_with(std::string_view("\x76\x2f\x31\x01", 4))) return "openexr";
    if (b.starts_with("\x89PNG\r\n\x1a\n")) return "png";
    if (b.starts_with("\xff\xd8\xff")) return "jpeg";
    for (const std::string_view tiff : {std::string_view("II*\0", 4), std::string_view("MM\0*", 4),
                                        std::string_view("II+\0", 4), std::string_view("MM\0+", 4)})
        if (b.starts_with(tiff)) return "tiff";
    return nullptr;
}

namespace {

std::string readImageBytes(const std::filesystem::path& file) {
    try {
        return readInputFile(file, "image file");
    } catch (const SceneError& e) {
        throw InputError(e.what());
    }
}

}  // namespace

ImageFile::ImageFile(const std::filesystem::path& file, const OIIO::ImageSpec* hint)
    : bytes_(readImageBytes(file)) {
    const char* format = imageFormatOf(bytes_);
    if (!format)
        throw InputError(file.string() +
                         ": not an image oitref reads (OpenEXR, PNG, JPEG or TIFF, told by its "
                         "first bytes)");
    proxy_ = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes_.data(), bytes_.size());
    input_ = OIIO::ImageInput::create(format);
    OIIO::ImageSpec spec;
    if (!input_ || !input_->set_ioproxy(proxy_.get()) ||
        !(hint ? input_->open(file.string(), spec, *hint) : input_->open(file.string(), spec)))
        throw InputError(file.string() + ": cannot read it as an image: " +
                         oneLine(input_ ? input_->geterror() : OIIO::geterror()));
    const int width = std::max(spec.width, spec.full_width);
    const int height = std::max(spec.height, spec.full_height);
    if (spec.width < 1 || spec.height < 1 || width > limits::kMaxViewport ||
        height > limits::kMaxViewport || spec.depth > 1)
        throw InputError(strprintf("%s: %dx%d is outside the 1..%d of oitref's images",
                                   file.c_str(), width, height, limits::kMaxViewport));
}

ImageFile::~ImageFile() {
    // The reader goes before the bytes it reads from.
    input_.reset();
    proxy_.reset();
}

}  // namespace oitref
