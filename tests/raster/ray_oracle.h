// An independent oracle for perspective tests: casts the ray through a pixel centre in double
// precision and intersects one view-space triangle (Moller-Trumbore).
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace oitref::test {

struct RayHit {
    double viewDepth;        // distance along -z
    glm::dvec3 barycentric;  // of vertices 0, 1, 2
};

// Camera at the origin looking down -z with a symmetric perspective (fovY in radians).
inline std::optional<RayHit> castPixelRay(int x, int y, int width, int height, double fovY,
                                          const glm::dvec3 v[3]) {
    const double aspect = double(width) / height, t = std::tan(fovY / 2);
    const double nx = 2.0 * (x + 0.5) / width - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / height;
    const glm::dvec3 d(nx * t * aspect, ny * t, -1.0);
    const glm::dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0];
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) return std::nullopt;
    const glm::dvec3 s = -v[0];
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double w = glm::dot(d, q) / det;
    const double dist = glm::dot(e2, q) / det;
    if (dist <= 0) return std::nullopt;
    return RayHit{dist, {1.0 - u - w, u, w}};
}

inline double minBarycentric(const RayHit& h) {
    return std::min({h.barycentric.x, h.barycentric.y, h.barycentric.z});
}

}  // namespace oitref::test
