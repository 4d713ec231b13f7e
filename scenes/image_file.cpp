// The checked opening of an image file (image_file.h).
#include "image_file.h"

#include "input_file.h"
#include "scene_error.h"

#include "raster/limits.h"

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

std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    for (std::size_t at; (at = text.find('\n')) != std::string::npos;) text.replace(at, 1, "; ");
    return text;
}

ImageFile::ImageFile(const std::filesystem::path& file, const OIIO::ImageSpec* hint)
    : ImageFile(readInputFile(file, "image file"), file.string(), hint) {}

ImageFile::ImageFile(std::string bytes, const std::string& name, const OIIO::ImageSpec* hint)
    : bytes_(std::move(bytes)) {
    const char* format = imageFormatOf(bytes_);
    if (!format)
        throw SceneError(name +
                         ": not an image oitref reads (OpenEXR, PNG, JPEG or TIFF, told by its "
                         "first bytes)");
    proxy_ = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes_.data(), bytes_.size());
    input_ = OIIO::ImageInput::create(format);
    OIIO::ImageSpec spec;
    if (!input_ || !input_->set_ioproxy(proxy_.get()) ||
        !(hint ? input_->open(name, spec, *hint) : input_->open(name, spec)))
        throw SceneError(name + ": cannot read it as an image: " +
                         oneLine(input_ ? input_->geterror() : OIIO::geterror()));
    const int width = std::max(spec.width, spec.full_width);
    const int height = std::max(spec.height, spec.full_height);
    if (spec.width < 1 || spec.height < 1 || width > limits::kMaxViewport ||
        height > limits::kMaxViewport || spec.depth > 1)
        throw SceneError(name + ": " + std::to_string(width) + "x" + std::to_string(height) +
                         " is outside the 1.." + std::to_string(limits::kMaxViewport) +
                         " of oitref's images");
}

ImageFile::~ImageFile() {
    // The reader goes before the bytes it reads from.
    input_.reset();
    proxy_.reset();
}

}  // namespace oitref
