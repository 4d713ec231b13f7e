// Writing one image file through OpenImageIO, without a time stamp and with the reason of a failed
// write: image_io.cpp's writer (defined there), shared with heat_map.cpp so that a heat map is
// written exactly as the images are. Only for app/'s .cpp files: it needs OpenImageIO's headers.
#pragma once

#include <OpenImageIO/imageio.h>

#include <filesystem>

namespace oitref {

// Writes `pixels` (of `type`, laid out as `spec` says) to `file`, the format chosen by its
// extension. Throws std::runtime_error with OpenImageIO's message, and errno's reason where it is
// one a write can have (a full disk, a size limit, an I/O error, a read-only file system).
void writeOiio(const std::filesystem::path& file, const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
               const void* pixels);

}  // namespace oitref
