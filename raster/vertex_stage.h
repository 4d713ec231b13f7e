// Vertex stage: object -> world -> view -> clip, and the per-vertex attributes the fragment
// stage interpolates. Runs on every vertex of every draw, once per frame. Clip coordinates are
// computed and kept in double up to snapping (docs/pipeline.md "Conventions"): the
// snapped vertex then depends on the scene, not on how a float product was rounded, and an
// independent implementation of the conventions finds the same one.
#pragma once

#include "mesh.h"

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace oitref {

class Executor;

struct ClipVertex {
    glm::dvec4 clip{0.0};  // (clip_from_view (view_from_world world_from_object)) p, in double
    glm::vec3 world{0.0f};
    glm::vec3 normal{0.0f};  // world space, not normalised (interpolation follows it)
    glm::vec2 uv{0.0f}, uv1{0.0f};
    float viewDepth = 0.0f;  // -z_view
};

// Vertex shading of vertices [first, first + out.size()) of one draw.
void shadeVertices(const Draw& draw, const View& view, std::size_t first,
                   std::span<ClipVertex> out);

// All draws, in parallel; result[i] receives draw i's vertices (its memory is reused).
void runVertexStage(std::span<const Draw> draws, const View& view, const Executor& executor,
                    std::vector<std::vector<ClipVertex>>& result);

}  // namespace oitref
