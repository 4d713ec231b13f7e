// What the pipeline knows of a projection matrix's depth: whether it is a perspective (w = -z)
// or orthographic (w = 1) projection along the view axis, and the view distances of its near
// and far planes. The light grid cuts its depth slices with it, and moment-based OIT warps
// depth with it, as a GPU shader would from its camera's planes.
#pragma once

#include <glm/glm.hpp>

namespace oitref {

struct ProjectionDepth {
    enum class Kind { Perspective, Orthographic, Other };
    Kind kind = Kind::Other;
    // View distances (-z_view) of NDC z = -1 and z = +1 (infinity for an infinite far plane);
    // 0 for Kind::Other.
    double nearDistance = 0.0, farDistance = 0.0;
};

// The kind and planes of an OpenGL-style projection (NDC z in [-1, 1]); Other for a matrix
// whose depth also depends on x or y, or whose w is neither -k z nor k (k > 0).
ProjectionDepth projectionDepth(const glm::dmat4& clipFromView);

}  // namespace oitref
