// The element counts a mesh file declares in its header, read before Assimp sees the file, for
// the formats whose header has them (OFF, PLY, binary STL): a header that promises more than
// the file can hold, or more triangles than the machine can render, is refused before Assimp
// allocates for it (invalid/OutOfMemory.off of the Assimp samples asks for 16 GB that way).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

namespace oitref {

struct DeclaredCounts {
    std::uint64_t vertices = 0, faces = 0;
    std::uint64_t minimumBytes = 0;  // the least the file must hold for them
};

// Nothing for other formats, or a header it cannot read (Assimp then reports the file).
std::optional<DeclaredCounts> declaredCounts(const std::filesystem::path& file);

}  // namespace oitref
