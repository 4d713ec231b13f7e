// Images made by another program, read for comparison with oitref's linear premultiplied RGBA:
// the colour space and alpha convention taken from the file (or overridden), the channels
// chosen by name, bottom-up read-backs flipped, and each value's quantization step kept as
// the interval of linear values its stored code stands for (docs/interop.md).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace oitref {

enum class InputColorSpace { Srgb, Linear };
enum class InputAlpha { Straight, Premultiplied };

struct ForeignImageOptions {
    std::optional<InputColorSpace> colorSpace;  // unset: from the file
    std::optional<InputAlpha> alpha;            // unset: from the file
    bool flipY = false;                         // row 0 of the file is the bottom row (GL)
};

// An image as linear premultiplied RGBA (row 0 on top), each value with the interval
// [low, high] of linear premultiplied values that the file's encoding stores the same way:
// value itself for float data, the step of its code for integer data (8-bit: 1/255) and half
// a unit in the last place for half floats. The top code of integer data stands for every
// value at or beyond it (an 8-bit PNG cannot say by how much a value exceeds 1), so its high
// end is infinite.
struct ForeignImage {
    std::filesystem::path file;
    int width = 0, height = 0;
    std::vector<glm::vec4> value, low, high;
    bool hasAlpha = true;  // false: R, G, B only; alpha is taken as 1 and not compared
    // The reference's edge-ambiguous mask (a channel of the EXRs oitref writes), when present.
    std::vector<std::uint8_t> edgeAmbiguous;
    std::string encoding;  // e.g. "8-bit sRGB, straight alpha (from the file)"
    bool quantized = false;
};

// Reads `file` through OpenImageIO. The defaults come from the file: the colour space OpenImageIO
// reports for it (PNG and JPEG sRGB, EXR linear; integer data without one is taken as sRGB,
// float data as linear), and straight alpha where the file stores unassociated alpha (PNG),
// premultiplied otherwise (EXR); premultiplied data encodes the premultiplied colour (an sRGB
// render target under premultiplied blending). Throws SceneError (scenes/image_file.h) for a
// missing or unreadable file or a size beyond the viewport limit, InputError for a truncated
// one, channels that are not there by name (R, G, B; A optional), or pixels that would need
// more memory than the run may use.
ForeignImage readForeignImage(const std::filesystem::path& file,
                              const ForeignImageOptions& options = {});

// The width and height in the file's header, read without its pixels; throws SceneError as
// readForeignImage does for a file that is missing or not an image.
std::pair<int, int> foreignImageSize(const std::filesystem::path& file);

// The choices' names on the command line ("srgb", "linear", "straight", "premultiplied").
std::optional<InputColorSpace> parseInputColorSpace(std::string_view text);
std::optional<InputAlpha> parseInputAlpha(std::string_view text);

}  // namespace oitref
