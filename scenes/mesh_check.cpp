// Checks a mesh from any source before it is used: finite numbers, indices in range, area.
#include "mesh_check.h"

#include "scene.h"

#include <string>

namespace oitref {

namespace {

template <class Vec>
void checkAttribute(const std::vector<Vec>& values, std::size_t count, const char* name,
                    std::string_view where) {
    const std::string at = std::string(where) + ": " + name;
    if (!values.empty() && values.size() != count)
        throw SceneError(at + ": " + std::to_string(values.size()) + " values for " +
                         std::to_string(count) + " positions");
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!allFinite(values[i]))
            throw SceneError(at + "[" + std::to_string(i) + "] is not finite (NaN or infinity)");
}

}  // namespace

void checkMesh(const Mesh& mesh, std::string_view where) {
    const std::string at(where);
    if (mesh.indices.size() % 3 != 0)
        throw SceneError(at + ": " + std::to_string(mesh.indices.size()) +
                         " indices is not a multiple of 3");
    // An empty mesh is almost always a mistake (a wrong file, a filtered-out primitive type);
    // rejecting it keeps "renders nothing" from passing as a result.
    if (mesh.indices.empty()) throw SceneError(at + ": the mesh has no triangles");
    checkAttribute(mesh.positions, mesh.positions.size(), "positions", where);
    checkAttribute(mesh.normals, mesh.positions.size(), "normals", where);
    checkAttribute(mesh.uvs, mesh.positions.size(), "uvs", where);
    checkAttribute(mesh.uvs1, mesh.positions.size(), "uvs1", where);
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= mesh.positions.size())
            throw SceneError(at + ": index " + std::to_string(mesh.indices[i]) + " at indices[" +
                             std::to_string(i) + "] is out of range (" +
                             std::to_string(mesh.positions.size()) + " positions)");
    // The same for a mesh whose every triangle is a point or a line (a file read as nonsense,
    // OFF/invalid.off of the Assimp samples): nothing of it can ever cover a pixel.
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::vec3 &a = mesh.positions[mesh.indices[t]],
                        &b = mesh.positions[mesh.indices[t + 1]],
                        &c = mesh.positions[mesh.indices[t + 2]];
        if (glm::cross(b - a, c - a) != glm::vec3(0.0f)) return;
    }
    throw SceneError(at + ": every triangle of the mesh is degenerate (no area): it cannot be "
                          "seen");
}

}  // namespace oitref
