// Vertex shading in chunks of 16384 vertices: clip coordinates in double, world position, view
// depth, inverse-transpose normals and uvs (vertex_stage.h).
#include "vertex_stage.h"

#include "executor.h"

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>

namespace oitref {

void shadeVertices(const Draw& draw, const View& view, std::size_t first,
                   std::span<ClipVertex> out) {
    const Mesh& mesh = *draw.mesh;
    const glm::mat4 viewFromObject = view.viewFromWorld * draw.worldFromObject;
    const glm::dmat4 clipFromObject =
        glm::dmat4(view.clipFromView) *
        (glm::dmat4(view.viewFromWorld) * glm::dmat4(draw.worldFromObject));
    // Normals transform by the inverse transpose so that non-uniform scale keeps them normal.
    const glm::mat3 normalFromObject = glm::inverseTranspose(glm::mat3(draw.worldFromObject));
    const bool hasNormals = !mesh.normals.empty();
    const bool hasUvs = !mesh.uvs.empty(), hasUvs1 = !mesh.uvs1.empty();
    for (std::size_t k = 0; k < out.size(); ++k) {
        const std::size_t i = first + k;
        const glm::vec4 p(mesh.positions[i], 1.0f);
        ClipVertex& v = out[k];
        v.clip = clipFromObject * glm::dvec4(p);
        v.world = glm::vec3(draw.worldFromObject * p);
        v.viewDepth = -(viewFromObject * p).z;
        v.normal = hasNormals ? normalFromObject * mesh.normals[i] : glm::vec3(0.0f);
        v.uv = hasUvs ? mesh.uvs[i] : glm::vec2(0.0f);
        v.uv1 = hasUvs1 ? mesh.uvs1[i] : glm::vec2(0.0f);
    }
}

void runVertexStage(std::span<const Draw> draws, const View& view, const Executor& executor,
                    std::vector<std::vector<ClipVertex>>& result) {
    result.resize(draws.size());
    for (std::size_t d = 0; d < draws.size(); ++d)
        result[d].resize(draws[d].mesh->positions.size());
    // Chunks of a fixed size keep the work independent of the thread count.
    constexpr std::size_t kChunk = 16384;
    struct Job {
        std::size_t draw, begin, end;
    };
    std::vector<Job> jobs;
    for (std::size_t d = 0; d < draws.size(); ++d)
        for (std::size_t b = 0; b < result[d].size(); b += kChunk)
            jobs.push_back({d, b, std::min(b + kChunk, result[d].size())});
    executor.parallelFor(jobs.size(), [&](std::size_t j) {
        const Job& job = jobs[j];
        shadeVertices(draws[job.draw], view, job.begin,
                      std::span(result[job.draw]).subspan(job.begin, job.end - job.begin));
    });
}

}  // namespace oitref
