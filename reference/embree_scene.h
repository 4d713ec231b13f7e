// Every Embree call of oitref lives behind this header (as Mitsuba isolates Embree in one
// file): a scene of world-space triangles, and the query "every triangle this ray crosses".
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

struct EmbreeHit {
    std::uint32_t primitive;  // index of the triangle in the scene
    float t;                  // ray parameter
    float u, v;               // barycentrics of the triangle's vertices 1 and 2
};

class EmbreeScene {
public:
    // Three vertices per triangle. threads = 0 lets Embree pick for the BVH build.
    EmbreeScene(std::span<const glm::vec3> triangleVertices, int threads);
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    // For up to 8 rays at once (a coherent Embree packet: neighbouring pixels), appends to
    // hits[i] every triangle ray i = origins[i] + t * directions[i] crosses for t in [0, tfar],
    // in BVH order, with duplicates: robust mode reports both triangles of a shared edge and
    // may report one triangle more than once. The caller sorts and deduplicates.
    void allHits(const glm::vec3 origins[8], const glm::vec3 directions[8], int count, float tfar,
                 std::vector<EmbreeHit> hits[8]) const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace oitref
