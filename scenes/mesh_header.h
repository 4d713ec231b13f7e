// The element counts a mesh file declares in its header, read before Assimp sees the file, for
// the formats whose header has them (OFF, PLY, binary STL): a header that promises more than
// the file can hold, or more triangles than the machine can render, is refused before Assimp
// allocates for it (invalid/OutOfMemory.off of the Assimp samples asks for 16 GB that way).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace oitref {

// Throws SceneError, prefixed by `name`, for a header that promises more than the file holds,
// and for a PLY header that does not end in an "end_header" line (Assimp 5.2 reads such a file
// forever). `bytes` are the file's, `file` gives its format by extension. Other formats, and
// headers it cannot read, are left to Assimp to report.
void checkMeshHeader(std::string_view bytes, const std::filesystem::path& file,
                     const std::string& name);

}  // namespace oitref
