// Assimp's row-major matrices as glm's column-major ones.
#pragma once

#include <assimp/matrix4x4.h>
#include <glm/glm.hpp>

namespace oitref {

inline glm::mat4 toGlm(const aiMatrix4x4& m) {
    // aiMatrix4x4 is row-major (a1..a4 is the first row); glm is column-major.
    return {m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2,
            m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4};
}

}  // namespace oitref
