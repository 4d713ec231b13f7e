// The generators: determinism per seed, outward-facing closed meshes and tubes, the cyclic
// triangles' overlaps and the copies' colour ramp.
#include "scenes/generators.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

namespace oitref {
namespace {

bool samePositions(const Mesh& a, const Mesh& b) {
    return a.positions == b.positions;
}

TEST(Generators, HairballIsDeterministicPerSeed) {
    const Mesh a = hairballMesh(7, 20, 1.0f, 0.01f, 6, 4);
    const Mesh b = hairballMesh(7, 20, 1.0f, 0.01f, 6, 4);
    const Mesh c = hairballMesh(8, 20, 1.0f, 0.01f, 6, 4);
    EXPECT_TRUE(samePositions(a, b));
    EXPECT_EQ(a.indices, b.indices);
    EXPECT_FALSE(samePositions(a, c));
    EXPECT_EQ(a.triangleCount(), 20u * 6u * 4u * 2u);
    for (const glm::vec3& p : a.positions) EXPECT_LE(glm::length(p), 1.0f + 0.01f + 1e-5f);
}

TEST(Generators, SoupIsDeterministicPerSeed) {
    const auto a = soupParts(3, 30, 1.0f, 0.3f, 0.1f, 0.9f);
    const auto b = soupParts(3, 30, 1.0f, 0.3f, 0.1f, 0.9f);
    const auto c = soupParts(4, 30, 1.0f, 0.3f, 0.1f, 0.9f);
    ASSERT_EQ(a.size(), 30u);
    bool anyDifferent = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_TRUE(samePositions(a[i].mesh, b[i].mesh));
        EXPECT_EQ(a[i].color, b[i].color);
        EXPECT_EQ(a[i].alpha, b[i].alpha);
        anyDifferent = anyDifferent || !samePositions(a[i].mesh, c[i].mesh);
        EXPECT_GE(*a[i].alpha, 0.1f);
        EXPECT_LE(*a[i].alpha, 0.9f);
    }
    EXPECT_TRUE(anyDifferent);
    // Through the loader as well: the same spec gives the same scene.
    const Scene s1 = loadScene("soup:seed=5,count=10");
    const Scene s2 = loadScene("soup:seed=5,count=10");
    for (std::size_t i = 0; i < 10; ++i) EXPECT_EQ(s1.meshes[i].positions, s2.meshes[i].positions);
}

// Signed volume of a closed mesh: positive when its triangles wind counter-clockwise seen
// from outside.
float signedVolume(const Mesh& m) {
    float v = 0.0f;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                        c = m.positions[m.indices[t + 2]];
        v += glm::dot(a, glm::cross(b, c)) / 6.0f;
    }
    return v;
}

TEST(Generators, ClosedMeshesFaceOutward) {
    EXPECT_NEAR(signedVolume(boxMesh({1, 2, 3})), 6.0f, 1e-4f);
    const float sphere = signedVolume(sphereMesh(1.0f, 32, 64));
    EXPECT_GT(sphere, 0.95f * 4.18879f);
    EXPECT_LT(sphere, 4.18879f);
}

TEST(Generators, TubeFacesOutward) {
    const glm::vec3 line[] = {{0, 0, 0}, {0, 0, 1}, {0, 0.5f, 2}};
    const Mesh m = tubeMesh(line, 0.1f, 8);
    EXPECT_EQ(m.triangleCount(), 2u * 8u * 2u);
    // Each triangle's geometric normal agrees with its vertices' outward normals.
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                        c = m.positions[m.indices[t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), m.normals[m.indices[t]]), 0.0f) << t;
    }
}

TEST(Generators, CyclicTrianglesOverlapInACycle) {
    const auto parts = cyclicTrianglesParts(2.0f, 0.2f);
    ASSERT_EQ(parts.size(), 4u);
    // Depth of triangle k's plane at (x, y), seen from +z (larger z is nearer the camera).
    auto depthAt = [&](std::size_t k, glm::vec2 p) {
        const auto& q = parts[k].mesh.positions;
        const glm::vec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);
        EXPECT_GT(n.z, 0.0f);  // front faces +z
        return q[0].z - (n.x * (p.x - q[0].x) + n.y * (p.y - q[0].y)) / n.z;
    };
    // Bar k and bar k+1 cross at these points; bar k+1 must be nearer there.
    const glm::vec2 crossings[4] = {{0.5f, 0.5f}, {0.5f, -0.5f}, {-0.5f, -0.5f}, {-0.5f, 0.5f}};
    for (std::size_t k = 0; k < 4; ++k)
        EXPECT_GT(depthAt((k + 1) % 4, crossings[k]), depthAt(k, crossings[k])) << k;
    EXPECT_EQ(parts[0].suffix, ".green");
    EXPECT_EQ(parts[3].color, glm::vec3(1, 1, 0));
}

TEST(Generators, CopyLooksGoFromColourAToB) {
    const auto looks = copyLooks(3, {1, 0, 0}, {0, 1, 1}, {1, 0, 1});
    ASSERT_EQ(looks.size(), 3u);
    EXPECT_EQ(looks[0].color, glm::vec3(0, 1, 1));
    EXPECT_EQ(looks[1].color, glm::vec3(0.5f, 0.5f, 1));
    EXPECT_EQ(looks[2].color, glm::vec3(1, 0, 1));
    EXPECT_EQ(looks[2].offset, glm::vec3(2, 0, 0));
}

}  // namespace
}  // namespace oitref
