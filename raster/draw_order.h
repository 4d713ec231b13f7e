// The order in which the application submits geometry. GPU strategies that sort do it on the
// CPU before drawing (seed 001 §2.3.1, seed 002 §3.2): the pipeline then bins and rasterizes the
// set-up triangles in that order instead of submission order. The depth order of docs/pipeline.md
// "Conventions" (depth, draw index, primitive index) is not affected: only which triangle a tile
// meets first.
#pragma once

#include "mesh.h"
#include "triangle_setup.h"

#include <cstdint>
#include <span>
#include <vector>

namespace oitref {

enum class DrawOrder {
    Submission,            // as submitted
    ObjectsBackToFront,    // draws by the depth of their world bounding box's centre
    TrianglesBackToFront,  // triangles by the depth of their centroid: the painter's algorithm
};

// The sort key of a point: its NDC depth (the quantity the depth test compares, monotonic in
// view depth for every OpenGL projection, the identity of the planes scene included). A point
// behind a perspective camera (clip w <= 0) counts as the nearest.
float drawOrderDepth(const glm::mat4& clipFromWorld, const glm::vec3& world);

// The indices of `triangles` in the order `order` draws them, farthest key first; equal keys
// keep submission order. Clipped pieces of one primitive share its key (the centroid of the
// primitive before clipping). Empty for DrawOrder::Submission.
void sortDrawOrder(DrawOrder order, std::span<const Draw> draws, const View& view,
                   std::span<const SetupTriangle> triangles, std::vector<std::uint32_t>& out);

}  // namespace oitref
