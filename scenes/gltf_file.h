// A glTF 2.0 file read and checked before Assimp sees it (glTF 2.0 specification, sections
// "GLB File Format Specification", "Nodes and Hierarchy", "Buffers and Buffer Views", "URIs",
// "Materials", "Textures", "Images", "Samplers", KHR_lights_punctual and KHR_texture_transform):
// the binary container's lengths against the file, the node hierarchy a set of disjoint trees
// within the stated limits, every buffer within its data, every file a URI names inside the file's
// folder (input_file.h), and the numbers within the ranges the specification gives. Assimp 5.2
// checks little of this: a cycle or a shared node overflows its stack or grows exponentially, a
// buffer is read from wherever its URI points, and a colour of 1e39 becomes an infinity.
#pragma once

#include "json_reader.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace oitref {

// Far beyond a model's node count: 100,000 nodes with a mesh each import in 4 s and 600 MB
// (2 cores, 2026-12-24); a million would take over a minute.
inline constexpr std::size_t kMaxGltfNodes = 100'000;
// Assimp walks the hierarchy recursively: a chain of 200,000 nodes overflows its stack.
inline constexpr int kMaxGltfNodeDepth = 1000;

struct GltfFile {
    Json json;
    std::string bytes;                       // the whole file, for Assimp
    std::optional<std::uint64_t> binLength;  // a GLB's BIN chunk, when it has one
    std::uint64_t binOffset = 0;             // where its data starts in `bytes`
};

// A URI's percent-encoding decoded (RFC 3986 section 2.1, as glTF 2.0 "URIs" asks); nothing
// for a '%' not followed by two hex digits.
std::optional<std::string> percentDecoded(std::string_view uri);

// Reads `file` (.gltf text or .glb container) through InputFile and parses its JSON. Throws
// SceneError naming the file for a container whose lengths disagree with the file.
GltfFile readGltfFile(const std::filesystem::path& file);

// The same for the bytes of a file read already, named `name` in messages.
GltfFile parseGltfFile(std::string bytes, const std::string& name);

// Whether Assimp may read `bytes` as glTF whatever the file's name: a GLB container, or JSON
// (Assimp tries any JSON file as glTF when no importer claims its extension). A mesh file that
// does is held to checkGltfFile too.
bool looksLikeGltf(std::string_view bytes);

// Throws SceneError "FILE: KEY: problem" for a document oitref cannot read as the specification
// says: see the file's opening; a version other than 2.x too. Reads the sizes (not the
// contents) of the buffers' files.
void checkGltfFile(const GltfFile& document, const std::filesystem::path& file);

}  // namespace oitref
