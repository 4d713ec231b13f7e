// The depth of a projection matrix: its kind and the view distances of its planes
// (projection.h).
#include "projection.h"

#include <limits>

namespace oitref {

ProjectionDepth projectionDepth(const glm::dmat4& P) {
    // P[column][row]: z_clip and w_clip from z alone; w = -k z or w = k (any k > 0: a scaled
    // matrix projects the same).
    const bool depthAlone = P[0][2] == 0.0 && P[1][2] == 0.0 && P[0][3] == 0.0 && P[1][3] == 0.0;
    ProjectionDepth d;
    if (depthAlone && P[2][3] < 0.0 && P[3][3] == 0.0)
        d.kind = ProjectionDepth::Kind::Perspective;
    else if (depthAlone && P[2][3] == 0.0 && P[3][3] > 0.0)
        d.kind = ProjectionDepth::Kind::Orthographic;
    else
        return d;
    // z_ndc = -1 and +1: where P22 z + P32 = -/+ (P23 z + P33); the far plane of an infinite
    // perspective (P22 = P23) is at infinity.
    d.nearDistance = (P[3][2] + P[3][3]) / (P[2][2] + P[2][3]);
    d.farDistance = P[2][2] == P[2][3] ? std::numeric_limits<double>::infinity()
                                       : (P[3][2] - P[3][3]) / (P[2][2] - P[2][3]);
    return d;
}

}  // namespace oitref
