// Mesh files through Assimp (OBJ, PLY, STL, OFF, glTF 2.0, and for oitref's own scenes whatever
// else Assimp reads), flattened into one mesh.
#pragma once

#include "assimp_file.h"

#include "raster/mesh.h"

#include <filesystem>

namespace oitref {

// All triangle meshes of the file, each placed by its node's transform, flattened into one mesh
// in the file's coordinate frame. The file's materials, cameras and lights are ignored (the
// scene gives its own). Normals missing from the file are generated smooth; points and lines
// are dropped. Throws SceneError naming the file when the file is missing, is not of a format
// `formats` allows, Assimp fails, or the result fails checkMesh().
Mesh importMesh(const std::filesystem::path& file, MeshFormats formats = MeshFormats::Checked);

}  // namespace oitref
