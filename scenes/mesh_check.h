// The checks every mesh passes before it enters a Scene, wherever it came from (file, generator,
// inline): the pipeline trusts meshes, so bad input is caught here with a message that says
// where, instead of as NaN pixels or an out-of-bounds read later.
#pragma once

#include "raster/mesh.h"

#include <string_view>

namespace oitref {

// Throws SceneError "WHERE: problem" for: no triangles, an index count not a multiple of 3, an
// index out of range, a non-finite position/normal/uv, or attribute arrays whose length differs
// from the position count.
void checkMesh(const Mesh& mesh, std::string_view where);

}  // namespace oitref
