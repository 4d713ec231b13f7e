// The generators' meshes and parts (quad, box, sphere, tube, hairball, cyclic triangles, soup,
// planes, copies), seeded through SplitMix64 (generators.h).
#include "generators.h"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <stdexcept>

namespace oitref {

namespace {

// SplitMix64 (Steele, Lea, Flood 2014): tiny, and unlike the <random> distributions its
// output is the same with every standard library, which seeded scenes rely on.
class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    // Uniform in [0, 1): the top 24 bits, exactly representable as a float.
    float unit() { return float(next() >> 40) * 0x1.0p-24f; }
    float range(float lo, float hi) { return lo + (hi - lo) * unit(); }
    glm::vec3 inCube() { return {range(-1, 1), range(-1, 1), range(-1, 1)}; }
    glm::vec3 inBall() {
        for (;;) {
            const glm::vec3 p = inCube();
            if (glm::dot(p, p) <= 1.0f) return p;
        }
    }
    glm::vec3 direction() {
        for (;;) {
            const glm::vec3 p = inBall();
            const float len = glm::length(p);
            if (len > 1e-3f) return p / len;
        }
    }

private:
    std::uint64_t state_;
};

glm::vec3 anyPerpendicular(const glm::vec3& t) {
    const glm::vec3 axis = std::abs(t.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(t, axis));
}

void append(Mesh& into, const Mesh& part) {
    const auto base = std::uint32_t(into.positions.size());
    into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
    into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
    for (std::uint32_t i : part.indices) into.indices.push_back(base + i);
}

}  // namespace

// Built by appending: GCC 12 reports a false -Wrestrict for "[" + std::to_string(i).
std::string indexSuffix(int i) {
    std::string s(1, '[');
    s += std::to_string(i);
    s += ']';
    return s;
}

Mesh quadMesh(glm::vec2 size) {
    const glm::vec2 h = size * 0.5f;
    Mesh m;
    m.positions = {{-h.x, -h.y, 0}, {h.x, -h.y, 0}, {h.x, h.y, 0}, {-h.x, h.y, 0}};
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

Mesh boxMesh(glm::vec3 size) {
    const glm::vec3 h = size * 0.5f;
    Mesh m;
    // Four vertices per face so that each face keeps its own normal; u x v = n makes the
    // corner order below counter-clockwise seen from outside.
    for (int axis = 0; axis < 3; ++axis) {
        for (float sign : {1.0f, -1.0f}) {
            glm::vec3 n(0.0f), u(0.0f), v(0.0f);
            n[axis] = sign;
            u[(axis + 1) % 3] = 1.0f;
            v[(axis + 2) % 3] = sign;
            const auto base = std::uint32_t(m.positions.size());
            for (const glm::vec2 c :
                 {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                m.positions.push_back(h * (n + c.x * u + c.y * v));
                m.normals.push_back(n);
            }
            for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
        }
    }
    return m;
}

Mesh sphereMesh(float radius, int latSegments, int lonSegments) {
    if (latSegments < 2 || lonSegments < 3)
        throw std::invalid_argument("a sphere needs at least 2 latitude and 3 longitude segments");
    Mesh m;
    for (int r = 0; r <= latSegments; ++r) {
        const float theta = glm::pi<float>() * float(r) / float(latSegments);
        for (int c = 0; c <= lonSegments; ++c) {
            const float phi = glm::two_pi<float>() * float(c) / float(lonSegments);
            const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta),
                              std::sin(theta) * std::cos(phi));
            m.positions.push_back(radius * n);
            m.normals.push_back(n);
            m.uvs.push_back({float(c) / float(lonSegments), float(r) / float(latSegments)});
        }
    }
    const auto at = [&](int r, int c) { return std::uint32_t(r * (lonSegments + 1) + c); };
    for (int r = 0; r < latSegments; ++r) {
        for (int c = 0; c < lonSegments; ++c) {
            // The pole rows would each give one zero-area triangle per quad: skip it.
            if (r != latSegments - 1)
                m.indices.insert(m.indices.end(), {at(r, c), at(r + 1, c), at(r + 1, c + 1)});
            if (r != 0)
                m.indices.insert(m.indices.end(), {at(r, c), at(r + 1, c + 1), at(r, c + 1)});
        }
    }
    return m;
}

Mesh tubeMesh(std::span<const glm::vec3> polyline, float radius, int sides) {
    if (sides < 3) throw std::invalid_argument("a tube needs at least 3 sides");
    std::vector<glm::vec3> points;
    for (const glm::vec3& p : polyline)
        if (points.empty() || glm::distance(points.back(), p) > 1e-6f) points.push_back(p);
    if (points.size() < 2) throw std::invalid_argument("a tube needs two distinct points");

    Mesh m;
    const std::size_t count = points.size();
    glm::vec3 normal(0.0f);
    for (std::size_t k = 0; k < count; ++k) {
        const glm::vec3 ahead = points[std::min(k + 1, count - 1)];
        const glm::vec3 behind = points[k == 0 ? 0 : k - 1];
        glm::vec3 tangent = ahead - behind;
        // A polyline that doubles back has no direction at its turn; keep the last one.
        if (glm::length(tangent) < 1e-6f) tangent = points[k] - behind;
        tangent = glm::normalize(tangent);
        // Parallel transport: project the previous frame onto the new normal plane.
        const glm::vec3 projected = normal - glm::dot(normal, tangent) * tangent;
        normal =
            glm::length(projected) > 1e-4f ? glm::normalize(projected) : anyPerpendicular(tangent);
        const glm::vec3 binormal = glm::cross(tangent, normal);
        for (int j = 0; j < sides; ++j) {
            const float a = glm::two_pi<float>() * float(j) / float(sides);
            const glm::vec3 dir = std::cos(a) * normal + std::sin(a) * binormal;
            m.positions.push_back(points[k] + radius * dir);
            m.normals.push_back(dir);
        }
    }
    const auto at = [&](std::size_t k, int j) {
        return std::uint32_t(k * std::size_t(sides) + std::size_t(j % sides));
    };
    for (std::size_t k = 0; k + 1 < count; ++k) {
        for (int j = 0; j < sides; ++j) {
            // Around the tube first, then along it: counter-clockwise seen from outside.
            m.indices.insert(m.indices.end(), {at(k, j), at(k, j + 1), at(k + 1, j + 1)});
            m.indices.insert(m.indices.end(), {at(k, j), at(k + 1, j + 1), at(k + 1, j)});
        }
    }
    return m;
}

Mesh hairballMesh(std::uint64_t seed, int count, float radius, float tubeRadius, int segments,
                  int sides) {
    if (count < 1 || segments < 1) throw std::invalid_argument("count and segments must be >= 1");
    Random random(seed);
    Mesh m;
    const float step = radius * 0.15f;
    std::vector<glm::vec3> walk;
    for (int t = 0; t < count; ++t) {
        walk.assign(1, random.inBall() * (radius * 0.9f));
        glm::vec3 dir = random.direction();
        for (int s = 0; s < segments; ++s) {
            dir = glm::normalize(dir + 0.6f * random.direction());
            // Steer back inside instead of leaving the sphere, so the ball stays dense.
            if (glm::length(walk.back() + step * dir) > radius)
                dir = glm::normalize(-walk.back() / radius + 0.3f * random.direction());
            walk.push_back(walk.back() + step * dir);
        }
        append(m, tubeMesh(walk, tubeRadius, sides));
    }
    return m;
}

std::vector<GeneratedPart> cyclicTrianglesParts(float size, float depth) {
    const float half = size * 0.5f, offset = size * 0.25f, width = size * 0.15f;
    // Bar 0 runs along +x at y = offset, from its base (z = +depth) to its apex (z = -depth);
    // bar k is bar 0 turned k quarter turns clockwise. Bar k crosses bar k+1 three quarters
    // along itself, where it is at z = -depth/2, and bar k+1 a quarter along, at +depth/2: so
    // each bar is in front of the one before it, all the way round.
    const glm::vec3 bar0[3] = {
        {-half, offset - width, depth}, {half, offset, -depth}, {-half, offset + width, depth}};
    const glm::vec3 colors[4] = {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}, {1, 1, 0}};
    const char* names[4] = {"green", "red", "blue", "yellow"};
    std::vector<GeneratedPart> parts;
    for (int k = 0; k < 4; ++k) {
        Mesh m;
        for (glm::vec3 p : bar0) {
            // Exact quarter turns (x, y) -> (y, -x): no rounding from cos/sin.
            for (int q = 0; q < k; ++q) p = {p.y, -p.x, p.z};
            m.positions.push_back(p);
        }
        m.indices = {0, 1, 2};
        parts.push_back({std::string(".") + names[k], std::move(m), colors[k], std::nullopt});
    }
    return parts;
}

std::vector<GeneratedPart> soupParts(std::uint64_t seed, int count, float extent, float size,
                                     float alphaMin, float alphaMax) {
    if (count < 1) throw std::invalid_argument("count must be >= 1");
    Random random(seed);
    std::vector<GeneratedPart> parts;
    parts.reserve(std::size_t(count));
    for (int i = 0; i < count; ++i) {
        const glm::vec3 centre = random.inCube() * extent;
        Mesh m;
        for (int v = 0; v < 3; ++v) m.positions.push_back(centre + random.inCube() * (0.5f * size));
        m.indices = {0, 1, 2};
        const glm::vec3 color(random.unit(), random.unit(), random.unit());
        const float alpha = random.range(alphaMin, alphaMax);
        parts.push_back({indexSuffix(i), std::move(m), color, alpha});
    }
    return parts;
}

float planeDepth(int i, int n) {
    return float(-0.9 + 1.8 * (double(i) + 0.5) / double(n));
}

glm::vec3 planeColor(int i) {
    return {float(37 * i % 101) / 100.0f, float(53 * i % 101) / 100.0f,
            float(71 * i % 101) / 100.0f};
}

std::vector<GeneratedPart> planesParts(int n, float alpha, bool backToFront) {
    if (n < 1) throw std::invalid_argument("n must be >= 1");
    std::vector<GeneratedPart> parts;
    parts.reserve(std::size_t(n));
    for (int k = 0; k < n; ++k) {
        const int i = backToFront ? n - 1 - k : k;
        const float z = planeDepth(i, n);
        Mesh m;
        m.positions = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, 1, z}};
        m.indices = {0, 1, 2, 0, 2, 3};
        parts.push_back({indexSuffix(i), std::move(m), planeColor(i), alpha});
    }
    return parts;
}

std::vector<CopyLook> copyLooks(int count, glm::vec3 offset, glm::vec3 from, glm::vec3 to) {
    if (count < 1) throw std::invalid_argument("count must be >= 1");
    std::vector<CopyLook> looks;
    for (int i = 0; i < count; ++i) {
        const float t = count > 1 ? float(i) / float(count - 1) : 0.0f;
        looks.push_back({float(i) * offset, glm::mix(from, to, t)});
    }
    return looks;
}

}  // namespace oitref
