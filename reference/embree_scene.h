// Every Embree call of oitref lives behind this header (as Mitsuba isolates Embree in one
// file): a scene of triangles parallel to the window, and the query "every triangle
// whose area Embree finds this pixel centre in".
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

namespace oitref {

// An Embree error, turned into an oitref error with Embree's message.
class EmbreeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class EmbreeScene {
public:
    // Three window-space vertices per triangle: x, y in pixels, each exactly representable in
    // float, and z in [0, 1], the same for the three (every triangle is parallel to the window).
    // threads = 0 lets Embree pick for the build.
    // Throws EmbreeError when the library culls back faces or has no filter functions.
    EmbreeScene(std::span<const glm::vec3> triangleVertices, int threads);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // For up to 8 points at once (a coherent Embree packet: neighbouring pixel centres),
    // appends to found[i] every triangle that Embree's robust ray-triangle test finds point i
    // in, shooting a ray along +z through it from z = -1: all of them, in BVH order. The point
    // must be exactly representable in float.
    void trianglesAt(const glm::vec2 points[8], int count,
                     std::vector<std::uint32_t> found[8]) const;

    // The Embree library's version, as 10000 major + 100 minor + patch (31305 for 3.13.5,
    // which docs/reference.md's bound was read from).
    int version() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace oitref
