// Opening an image file to read, with the checks every reader of oitref makes: the file is read
// under the rule of scenes/input_file.h (a regular file within the memory budget; never a FIFO
// or a device), its format is told by its first bytes and must be one oitref reads (OpenEXR,
// PNG, JPEG, TIFF), OpenImageIO reads it from memory with that format's reader only (asked to
// guess, it tries every reader it has, and its IFF reader seeks forever on some inputs), and
// its size is one oitref renders. Hold a QuietStderr (quiet_stderr.h) around the open and the
// reads.
#pragma once

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>
#include <string>

namespace oitref {

// Messages of OpenImageIO may span lines ("PNG read error: ...\nPNG library error"); a
// command's error is one line: the line breaks become "; ".
std::string oneLine(std::string text);

// The OpenImageIO format name ("openexr", "png", "jpeg", "tiff") of an image whose file starts
// with `head`, or nullptr for anything else.
const char* imageFormatOf(std::string_view head);

class ImageFile {
public:
    // Throws SceneError naming the file: missing, not a regular file, too large for the memory
    // budget, not of an accepted format, unreadable, or outside 1..kMaxViewport a side.
    explicit ImageFile(const std::filesystem::path& file, const OIIO::ImageSpec* hint = nullptr);
    // The same checks for an image's bytes held already (one inside a glTF document), called
    // `name` in messages.
    ImageFile(std::string bytes, const std::string& name, const OIIO::ImageSpec* hint = nullptr);
    ~ImageFile();
    ImageFile(const ImageFile&) = delete;
    ImageFile& operator=(const ImageFile&) = delete;

    const OIIO::ImageSpec& spec() const { return input_->spec(); }
    OIIO::ImageInput& input() { return *input_; }

private:
    std::string bytes_;
    std::unique_ptr<OIIO::Filesystem::IOMemReader> proxy_;
    std::unique_ptr<OIIO::ImageInput> input_;
};

}  // namespace oitref
