// Opening an image file to read, with the checks every reader of oitref makes: the file exists,
// OpenImageIO can open it, and its size is one oitref renders. Hold a QuietStderr
// (quiet_stderr.h) around the open and the reads.
#pragma once

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>

namespace oitref {

// Throws InputError naming the file: missing, not an image, or outside 1..kMaxViewport a side.
std::unique_ptr<OIIO::ImageInput> openImage(const std::filesystem::path& file,
                                            const OIIO::ImageSpec* hint = nullptr);

}  // namespace oitref
