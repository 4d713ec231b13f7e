// A file read through Assimp with oitref's checks: its header sanity-checked, its positions and
// normals finite, nothing dropped in silence (Assimp's "dropped" warnings become errors), then
// post-processed. Every file Assimp opens (the file itself, a glTF's buffers, an OBJ's
// materials) is opened under the rule of input_file.h: inside the file's folder or an allowed
// root, a regular file within the memory budget. Every Assimp read of oitref goes through here
// (mesh_import.cpp, gltf_scene.cpp).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

struct aiScene;

namespace oitref {

// Which of Assimp's importers may read a file: those of the formats whose structure oitref checks
// before Assimp does, or has none to check (OBJ, PLY, STL, OFF, glTF 2.0, by extension), or, for
// oitref's own files (the catalogue's scenes), any: Assimp's other importers recurse through
// what a file nests (a COLLADA file of 100,000 nested nodes overflows the stack).
enum class MeshFormats { Checked, Any };

// How a file spells the names of the files it refers to: as paths (an OBJ's material
// library), or as URIs with percent-encoding (glTF 2.0 "URIs"), which Assimp 5.2 passes on
// undecoded ("a%20b.bin" for "a b.bin").
enum class FileNames { Paths, Uris };

class AssimpFile {
public:
    // Reads `file`, whose bytes are `bytes` (read by the caller through InputFile), and applies
    // `postProcessing` (aiPostProcessSteps flags) after the checks. Throws SceneError naming
    // the file when it is not of a format `formats` allows (Checked: only those importers are
    // left to Assimp, which would otherwise probe every one it has for a file its extension's
    // importer declines), when Assimp fails or drops data, when a file it opens breaks the
    // rule, or when a position or normal is not finite. Imports are serialised: Assimp's
    // logger is global.
    AssimpFile(const std::filesystem::path& file, std::string bytes, unsigned postProcessing,
               FileNames names = FileNames::Paths, MeshFormats formats = MeshFormats::Checked);
    ~AssimpFile();
    AssimpFile(const AssimpFile&) = delete;
    AssimpFile& operator=(const AssimpFile&) = delete;

    const aiScene& scene() const { return *scene_; }
    const std::string& name() const { return name_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    const aiScene* scene_ = nullptr;
    std::string name_;
};

}  // namespace oitref
