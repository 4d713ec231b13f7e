// Geometry the pipeline draws: an indexed triangle mesh in object space, and a draw call that
// places it in the world with a material.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace oitref {

// True when no component is NaN or infinite.
template <int N, class T> bool allFinite(const glm::vec<N, T>& v) {
    for (int i = 0; i < N; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;      // one per position; empty = flat face normals
    std::vector<glm::vec2> uvs;          // one per position, or empty
    std::vector<glm::vec2> uvs1;         // a second set (glTF's TEXCOORD_1), the same way
    std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise = front

    std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Draw {
    const Mesh* mesh = nullptr;
    glm::mat4 worldFromObject{1.0f};
    std::uint32_t materialIndex = 0;
    std::uint32_t objectId = 0;
};

// The camera as the pipeline sees it: two transforms and the framebuffer size. The projection
// is OpenGL-style (NDC z in [-1, 1]); window y grows downwards so that row 0 is the top row.
struct View {
    glm::mat4 viewFromWorld{1.0f};
    glm::mat4 clipFromView{1.0f};
    int width = 0;
    int height = 0;

    glm::mat4 clipFromWorld() const { return clipFromView * viewFromWorld; }
    glm::vec3 eyeWorld() const { return glm::vec3(glm::inverse(viewFromWorld)[3]); }
};

}  // namespace oitref
