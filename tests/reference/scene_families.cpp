// The adversarial scene families (scene_families.h). Scenes meant to put edges and vertices
// exactly on pixel centres use "pixel space": power-of-two viewports and a projection whose
// arithmetic is exact (world x, y are window pixels), or a perspective projection with
// power-of-two focal lengths and view depths, so that the snapped positions are exactly the
// intended ones.
#include "scene_families.h"

#include "raster/limits.h"
#include "scenes/texture_generators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace oitref::test {

namespace {

// SplitMix64 (Steele, Lea and Flood 2014): a seed gives the same numbers everywhere.
struct Rng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * 0x1.0p-53; }
    double range(double a, double b) { return a + (b - a) * uniform(); }
    int integer(int lo, int hi) { return lo + int(next() % std::uint64_t(hi - lo + 1)); }
    bool chance(double p) { return uniform() < p; }
    template <class T, std::size_t N> T pick(const std::array<T, N>& v) {
        return v[std::size_t(next() % N)];
    }
};

Rng seeded(std::uint64_t seed, std::uint64_t family) {
    Rng r{seed * 0x2545F4914F6CDD1Dull + family};
    r.next();
    return r;
}

float alphaOf(Rng& r) {
    switch (r.integer(0, 5)) {
    case 0: return 0.0f;
    case 1: return 1e-3f;
    case 2: return 1.0f;  // opaque
    case 3: return 0.5f;
    default: return float(r.range(0.05, 0.95));
    }
}

CullMode cullOf(Rng& r) {
    const int c = r.integer(0, 3);
    return c == 0 ? CullMode::Back : c == 1 ? CullMode::Front : CullMode::None;
}

std::uint32_t addUnlit(Scene& s, Rng& r, float alpha, CullMode cull) {
    UnlitMaterial m;
    m.name = std::to_string(s.materials.size());
    m.color = glm::vec3{float(r.uniform()), float(r.uniform()), float(r.uniform())};
    m.alpha.value = alpha;
    m.cull = cull;
    s.materials.push_back(m);
    return std::uint32_t(s.materials.size() - 1);
}

std::uint32_t addLambert(Scene& s, Rng& r, float alpha, CullMode cull) {
    LambertMaterial m;
    m.name = std::to_string(s.materials.size());
    m.color = glm::vec3{float(r.uniform()), float(r.uniform()), float(r.uniform())};
    m.alpha.value = alpha;
    m.cull = cull;
    s.materials.push_back(m);
    return std::uint32_t(s.materials.size() - 1);
}

// One object per call, drawn in call order, with an identity transform.
void addObject(Scene& s, Mesh mesh, std::uint32_t material) {
    s.meshes.push_back(std::move(mesh));
    const auto id = std::uint32_t(s.objects.size());
    s.objects.push_back({std::to_string(id), s.meshes.size() - 1, material, glm::mat4(1.0f), id});
}

void addTriangle(Mesh& m, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const auto base = std::uint32_t(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c});
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
}

// One triangle as an object of its own, unlit, with a random colour and alpha.
void addLoneTriangle(Scene& s, Rng& r, glm::vec3 a, glm::vec3 b, glm::vec3 c, CullMode cull) {
    Mesh m;
    addTriangle(m, a, b, c);
    addObject(s, std::move(m), addUnlit(s, r, alphaOf(r), cull));
}

// A coordinate rounded to the sub-pixel grid, so that the intended position is the snapped one.
float onGrid(double v) {
    return float(std::round(v * 256.0) / 256.0);
}

// Cull none mostly, else any mode.
CullMode mostlyTwoSided(Rng& r) {
    return r.chance(0.7) ? CullMode::None : cullOf(r);
}

void background(Scene& s, Rng& r) {
    if (r.chance(0.5)) return;  // transparent black
    s.background = glm::vec4{float(r.uniform()), float(r.uniform()), float(r.uniform()), 1.0f};
}

// Explicit matrices with x, y in window pixels (y down) and z in NDC: exact for power-of-two
// viewports, where 2 / width is exact and so is every step to the window coordinate.
Scene pixelSpace(int width, int height) {
    Scene s;
    s.camera.explicitMatrices = true;
    s.camera.width = width;
    s.camera.height = height;
    glm::mat4 p(1.0f);
    p[0][0] = 2.0f / float(width);
    p[1][1] = -2.0f / float(height);
    p[3][0] = -1.0f;
    p[3][1] = 1.0f;
    s.camera.clipFromView = p;
    return s;
}

// A perspective projection looking down -z from the origin, OpenGL-style.
glm::mat4 perspective(float fx, float fy, float nearPlane, float farPlane) {
    glm::mat4 p(0.0f);
    p[0][0] = fx;
    p[1][1] = fy;
    p[2][2] = -(farPlane + nearPlane) / (farPlane - nearPlane);
    p[2][3] = -1.0f;
    p[3][2] = -2.0f * farPlane * nearPlane / (farPlane - nearPlane);
    return p;
}

int powerOfTwo(Rng& r, int lo, int hi) {
    return 1 << r.integer(lo, hi);
}

// Pixel space with a width and then a height of 2^lo to 2^hi (each draw its own statement:
// the order in which function arguments are evaluated is unspecified, and a scene must not
// depend on the compiler).
Scene pixelSpace(Rng& r, int lo, int hi) {
    const int width = powerOfTwo(r, lo, hi);
    const int height = powerOfTwo(r, lo, hi);
    return pixelSpace(width, height);
}

// A dyadic depth in (-0.95, 0.95), exact in float.
float dyadicDepth(Rng& r) {
    return float(r.integer(-972, 972)) / 1024.0f;
}

// Offsets of a vertex from a pixel centre that stress snapping and ties: on the centre, half a
// sub-pixel either way (nearbyint's ties), a sub-pixel, a pixel corner.
float centreOffset(Rng& r) {
    return r.pick(
        std::array<float, 7>{0.0f, 0.0f, 0.5f / 256, -0.5f / 256, 1.0f / 256, -1.0f / 256, 0.5f});
}

// The centre of a pixel from lo to hi, moved by centreOffset.
float nearCentre(Rng& r, int lo, int hi) {
    const float centre = float(r.integer(lo, hi)) + 0.5f;
    return centre + centreOffset(r);
}

Scene soup(std::uint64_t seed) {
    Rng r = seeded(seed, 1);
    int width = r.integer(1, 48), height = r.integer(1, 48);
    if (seed % 97 == 0) {
        const std::array<std::array<int, 2>, 3> odd{{{1, 1}, {7, 1000}, {333, 217}}};
        const auto wh = odd[std::size_t(seed / 97 % 3)];
        width = wh[0], height = wh[1];
    }
    Scene s;
    s.camera.explicitMatrices = true;
    s.camera.width = width;
    s.camera.height = height;
    const bool perspectiveCamera = r.chance(0.6);
    const float nearPlane = float(r.range(0.1, 1.0)), farPlane = float(r.range(4.0, 40.0));
    const float f = float(1.0 / std::tan(r.range(0.2, 1.2)));
    if (perspectiveCamera)
        s.camera.clipFromView =
            perspective(f * float(height) / float(width), f, nearPlane, farPlane);
    const bool lit = r.chance(0.1);
    if (lit) {
        s.lights.ambient = glm::vec3(0.2f);
        s.lights.points.push_back({glm::vec3(0.5f, 1.0f, 1.0f), glm::vec3(1.0f), 3.0f, 0.0f});
    }
    background(s, r);
    const int count = r.chance(0.1) ? r.integer(100, 300) : r.integer(1, 60);
    for (int i = 0; i < count; ++i) {
        const double size = std::exp(r.range(std::log(0.002), std::log(1.5)));
        glm::dvec3 c{r.range(-1.2, 1.2), r.range(-1.2, 1.2), r.range(-0.95, 0.95)};
        if (perspectiveCamera) {
            const double z =
                -std::exp(r.range(std::log(nearPlane * 0.5), std::log(farPlane * 1.2)));
            c = glm::dvec3(c.x * -z / f, c.y * -z / f, z);
        }
        const double scale = perspectiveCamera ? -c.z / f : 1.0;
        Mesh m;
        std::array<glm::vec3, 3> v;
        for (glm::vec3& p : v)
            p = glm::vec3(c +
                          size * scale *
                              glm::dvec3{r.range(-1, 1), r.range(-1, 1),
                                         perspectiveCamera ? r.range(-1, 1) * 3 : r.range(-1, 1)});
        addTriangle(m, v[0], v[1], v[2]);
        const float alpha = alphaOf(r);
        const CullMode cull = cullOf(r);
        addObject(s, std::move(m),
                  lit ? addLambert(s, r, alpha, cull) : addUnlit(s, r, alpha, cull));
    }
    return s;
}

Scene grid(std::uint64_t seed) {
    Rng r = seeded(seed, 2);
    Scene s = pixelSpace(r, 2, 6);
    background(s, r);
    const int layers = r.integer(1, 4);
    for (int layer = 0; layer < layers; ++layer) {
        const int cell = r.integer(1, 4);
        const int nx = r.integer(1, s.camera.width / cell + 2),
                  ny = r.integer(1, s.camera.height / cell + 2);
        const float ox = nearCentre(r, -2, 3), oy = nearCentre(r, -2, 3);
        const bool flatDepth = r.chance(0.5);
        const float depth = dyadicDepth(r);
        const bool twoDraws = r.chance(0.25);  // alternate cells between two draws
        const double keep = r.pick(std::array<double, 3>{1.0, 0.85, 0.5});
        std::vector<float> z(std::size_t((nx + 1) * (ny + 1)));
        for (float& v : z) v = flatDepth ? depth : dyadicDepth(r);
        Mesh meshes[2];
        for (Mesh& m : meshes)
            for (int j = 0; j <= ny; ++j)
                for (int i = 0; i <= nx; ++i)
                    m.positions.push_back({ox + float(i * cell), oy + float(j * cell),
                                           z[std::size_t(j * (nx + 1) + i)]});
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                if (!r.chance(keep)) continue;  // a hole: its edges are boundary edges
                const auto a = std::uint32_t(j * (nx + 1) + i), b = a + 1,
                           c = a + std::uint32_t(nx + 1), d = c + 1;
                Mesh& m = meshes[twoDraws ? (i + j) % 2 : 0];
                if (r.chance(0.5))
                    m.indices.insert(m.indices.end(), {a, d, b, a, c, d});
                else
                    m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
            }
        const CullMode cull = r.chance(0.8) ? CullMode::None : cullOf(r);
        const std::uint32_t material = addUnlit(s, r, alphaOf(r), cull);
        for (Mesh& m : meshes)
            if (!m.indices.empty()) addObject(s, std::move(m), material);
    }
    return s;
}

Scene fan(std::uint64_t seed) {
    Rng r = seeded(seed, 3);
    Scene s = pixelSpace(r, 3, 6);
    background(s, r);
    const int fans = r.integer(1, 3);
    for (int k = 0; k < fans; ++k) {
        const float cx = nearCentre(r, 0, s.camera.width - 1);
        const glm::vec2 centre(cx, nearCentre(r, 0, s.camera.height - 1));
        // Ring vertices on pixel centres around the centre, ordered by angle.
        const int spokes = r.integer(3, 16);
        std::vector<glm::vec2> ring;
        for (int i = 0; i < spokes; ++i) {
            const double angle = 2 * M_PI * (i + r.range(0.0, 0.8)) / spokes;
            const double radius = r.range(1.0, 12.0);
            ring.push_back(glm::vec2(std::round(radius * std::cos(angle)),
                                     std::round(radius * std::sin(angle))));
        }
        std::sort(ring.begin(), ring.end(), [](glm::vec2 a, glm::vec2 b) {
            return std::atan2(a.y, a.x) < std::atan2(b.y, b.x);
        });
        ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
        Mesh m;
        m.positions.push_back({centre.x, centre.y, dyadicDepth(r)});
        for (const glm::vec2& v : ring)
            m.positions.push_back({std::floor(centre.x) + 0.5f + v.x,
                                   std::floor(centre.y) + 0.5f + v.y, dyadicDepth(r)});
        const bool closed = r.chance(0.5);
        const auto n = std::uint32_t(ring.size());
        for (std::uint32_t i = 0; i + (closed ? 0 : 1) < n; ++i)
            m.indices.insert(m.indices.end(), {0, 1 + i, 1 + (i + 1) % n});
        if (!m.indices.empty())
            addObject(s, std::move(m), addUnlit(s, r, alphaOf(r), CullMode::None));
    }
    return s;
}

Scene strip(std::uint64_t seed) {
    Rng r = seeded(seed, 4);
    const int width = powerOfTwo(r, 3, 7), height = powerOfTwo(r, 3, 6);
    Scene s;
    s.camera.explicitMatrices = true;
    s.camera.width = width;
    s.camera.height = height;
    // Perspective with power-of-two focal lengths and view depths -2^k: x_clip / w_clip is
    // then exactly the intended NDC coordinate.
    const float fy = float(powerOfTwo(r, 0, 1)), fx = fy * float(height) / float(width);
    s.camera.clipFromView = perspective(fx, fy, 0.25f, 64.0f);
    background(s, r);
    const auto toView = [&](double xw, double yw, int k) {
        const double w = std::ldexp(1.0, k);
        const double xn = 2.0 * xw / width - 1.0, yn = 1.0 - 2.0 * yw / height;
        return glm::vec3(float(xn * w / fx), float(yn * w / fy), float(-w));
    };
    const int strips = r.integer(1, 3);
    for (int k = 0; k < strips; ++k) {
        const bool vertical = r.chance(0.3);
        const int cells = r.integer(1, 12);
        const int steps = r.integer(1, 12);
        const double step = steps * (r.chance(0.3) ? 0.5 : 1.0);
        const double along0 = nearCentre(r, -3, 4);
        const double across0 = nearCentre(r, -1, vertical ? width : height);
        const int width1 = r.integer(1, 6);
        const double across1 = across0 + width1 + (r.chance(0.3) ? centreOffset(r) : 0.0);
        Mesh m;
        for (int i = 0; i <= cells; ++i) {
            const double a = along0 + i * step;
            for (const double c : {across0, across1}) {
                const int depth = r.integer(0, 3);
                m.positions.push_back(vertical ? toView(c, a, depth) : toView(a, c, depth));
            }
        }
        for (std::uint32_t i = 0; i < std::uint32_t(cells); ++i) {
            const std::uint32_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
            m.indices.insert(m.indices.end(), {a, b, c, c, b, d});
        }
        addObject(s, std::move(m), addUnlit(s, r, alphaOf(r), CullMode::None));
    }
    return s;
}

Scene boundary(std::uint64_t seed) {
    Rng r = seeded(seed, 5);
    Scene s = pixelSpace(r, 2, 5);
    background(s, r);
    const int objects = r.integer(1, 6);
    for (int k = 0; k < objects; ++k) {
        const auto centre = [&] {
            return glm::vec2{float(r.integer(-1, s.camera.width)) + 0.5f,
                             float(r.integer(-1, s.camera.height)) + 0.5f};
        };
        const float z = dyadicDepth(r);
        Mesh m;
        if (r.chance(0.5)) {
            // An axis-aligned rectangle from centre to centre: its top and left edges run
            // through centres it owns, its bottom and right ones through centres it does not.
            const glm::vec2 a = centre(),
                            b = a + glm::vec2{float(r.integer(1, 6)), float(r.integer(1, 6))};
            const glm::vec3 p00(a.x, a.y, z), p10(b.x, a.y, z), p01(a.x, b.y, z), p11(b.x, b.y, z);
            if (r.chance(0.5)) {
                addTriangle(m, p00, p01, p11);
                addTriangle(m, p00, p11, p10);
            } else {
                addTriangle(m, p00, p01, p10);
                addTriangle(m, p10, p01, p11);
            }
        } else {
            // A triangle with vertices on centres, edges at slopes through more centres.
            const glm::vec2 a = centre();
            const int dx = r.integer(-6, 6), dy = r.integer(-6, 6);
            const int ex = r.integer(-6, 6), ey = r.integer(-6, 6);
            addTriangle(m, {a.x, a.y, z}, {a.x + float(dx), a.y + float(dy), z},
                        {a.x + float(ex), a.y + float(ey), z});
        }
        const CullMode cull = mostlyTwoSided(r);
        addObject(s, std::move(m), addUnlit(s, r, alphaOf(r), cull));
    }
    return s;
}

Scene sliver(std::uint64_t seed) {
    Rng r = seeded(seed, 6);
    Scene s = pixelSpace(r, 2, 5);
    background(s, r);
    const float w = float(s.camera.width), h = float(s.camera.height);
    const int count = r.integer(1, 40);
    for (int k = 0; k < count; ++k) {
        const float z = dyadicDepth(r);
        glm::vec3 a, b, c;
        switch (r.integer(0, 2)) {
        case 0: {  // long and thin: the third vertex a few sub-pixels off the line
            a = {onGrid(r.range(-2, w + 2)), onGrid(r.range(-2, h + 2)), z};
            b = {onGrid(r.range(-2, w + 2)), onGrid(r.range(-2, h + 2)), z};
            const glm::vec2 mid = 0.5f * (glm::vec2(a) + glm::vec2(b));
            const glm::vec2 n = glm::normalize(glm::vec2(b.y - a.y, a.x - b.x) + 1e-6f);
            const float off = float(r.integer(-4, 4)) / 256.0f;
            c = {onGrid(mid.x + n.x * off + r.range(-0.3, 0.3)), onGrid(mid.y + n.y * off),
                 dyadicDepth(r)};
            break;
        }
        case 1: {  // sub-pixel, around a centre
            const glm::vec2 p(float(r.integer(0, int(w) - 1)) + 0.5f,
                              float(r.integer(0, int(h) - 1)) + 0.5f);
            const auto near = [&] {
                return glm::vec3{p.x + float(r.integer(-96, 96)) / 256.0f,
                                 p.y + float(r.integer(-96, 96)) / 256.0f, z};
            };
            a = near(), b = near(), c = near();
            break;
        }
        default: {  // nearly collinear grid points: twice the area is a few sub-pixels^2
            const glm::vec2 p{onGrid(r.range(0, w)), onGrid(r.range(0, h))};
            const int dx = r.integer(-1500, 1500), dy = r.integer(-1500, 1500);
            a = {p.x, p.y, z};
            b = {p.x + float(dx) / 256.0f, p.y + float(dy) / 256.0f, dyadicDepth(r)};
            c = {p.x + float(2 * dx + r.integer(-1, 1)) / 256.0f,
                 p.y + float(2 * dy + r.integer(-1, 1)) / 256.0f, dyadicDepth(r)};
            break;
        }
        }
        addLoneTriangle(s, r, a, b, c, mostlyTwoSided(r));
    }
    return s;
}

Scene clip(std::uint64_t seed) {
    Rng r = seeded(seed, 7);
    Scene s;
    s.camera.explicitMatrices = true;
    s.camera.width = r.integer(4, 40);
    s.camera.height = r.integer(4, 40);
    const bool perspectiveCamera = r.chance(0.7);
    const float nearPlane = float(r.range(0.05, 1.0)), farPlane = float(r.range(2.0, 30.0));
    if (perspectiveCamera) {
        const float fx = float(r.range(0.5, 3.0)), fy = float(r.range(0.5, 3.0));
        s.camera.clipFromView = perspective(fx, fy, nearPlane, farPlane);
    }
    background(s, r);
    const int count = r.integer(1, 20);
    for (int k = 0; k < count; ++k) {
        std::array<glm::vec3, 3> v;
        const int kind = r.integer(0, 3);
        for (glm::vec3& p : v) {
            if (!perspectiveCamera || kind == 2) {
                // Far into the guard band and beyond: NDC coordinates up to 10^5.
                const double reach = std::exp(r.range(0.0, std::log(1e5)));
                p = glm::vec3{float(r.range(-reach, reach)), float(r.range(-reach, reach)),
                              float(r.range(-1.5, 1.5))};
                if (perspectiveCamera) p.z = float(-r.range(nearPlane, farPlane));
                continue;
            }
            // View depths from behind the camera to beyond the far plane, w near 0 included.
            const double z = kind == 0   ? r.range(-farPlane * 0.5, nearPlane * 2.0)
                             : kind == 1 ? r.range(-farPlane * 1.5, -farPlane * 0.7)
                                         : -r.range(-0.01, 0.01);
            const double spread = std::max(0.5, std::abs(z));
            p = glm::vec3{float(r.range(-spread, spread)), float(r.range(-spread, spread)),
                          float(z)};
        }
        addLoneTriangle(s, r, v[0], v[1], v[2], mostlyTwoSided(r));
    }
    return s;
}

Scene ties(std::uint64_t seed) {
    Rng r = seeded(seed, 8);
    Scene s = pixelSpace(r, 2, 5);
    background(s, r);
    const float w = float(s.camera.width), h = float(s.camera.height);
    const int bases = r.integer(1, 4);
    for (int k = 0; k < bases; ++k) {
        const float z = dyadicDepth(r);
        const bool flat = r.chance(0.6);
        std::array<glm::vec3, 3> v;
        for (glm::vec3& p : v)
            p = {float(r.integer(-8, int(w) * 8 + 8)) / 8.0f,
                 float(r.integer(-8, int(h) * 8 + 8)) / 8.0f, flat ? z : dyadicDepth(r)};
        // The same triangle in several draws (equal depths: ties broken by draw), and twice in
        // one draw (broken by primitive).
        const int copies = r.integer(2, 5);
        for (int c = 0; c < copies; ++c) {
            Mesh m;
            addTriangle(m, v[0], v[1], v[2]);
            if (r.chance(0.3)) addTriangle(m, v[0], v[1], v[2]);
            if (r.chance(0.3)) addTriangle(m, v[2], v[0], v[1]);  // the same, rotated
            addObject(s, std::move(m), addUnlit(s, r, alphaOf(r), CullMode::None));
        }
    }
    return s;
}

Scene deep(std::uint64_t seed) {
    Rng r = seeded(seed, 9);
    const int width = r.integer(2, 16);
    Scene s = pixelSpace(width, r.integer(2, 16));
    background(s, r);
    const float w = float(s.camera.width), h = float(s.camera.height);
    const int layers = r.integer(65, 150);
    const bool oneDraw = r.chance(0.3);
    Mesh all;
    const std::uint32_t shared = addUnlit(s, r, float(r.range(0.02, 0.3)), CullMode::None);
    for (int k = 0; k < layers; ++k) {
        const float z = r.chance(0.2) ? 0.25f : float(r.range(-0.95, 0.95));  // some tie
        Mesh m;
        const float x0 = float(r.range(-2, 1)), y0 = float(r.range(-2, 1));
        const float x1 = w + float(r.range(-1, 2)), y1 = h + float(r.range(-1, 2));
        addTriangle(oneDraw ? all : m, {x0, y0, z}, {x0, y1, z}, {x1, y1, z});
        addTriangle(oneDraw ? all : m, {x0, y0, z}, {x1, y1, z}, {x1, y0, z});
        if (!oneDraw) {
            const float alpha = r.chance(0.03) ? 1.0f : float(r.range(0.02, 0.3));
            addObject(s, std::move(m), addUnlit(s, r, alpha, CullMode::None));
        }
    }
    if (oneDraw) addObject(s, std::move(all), shared);
    return s;
}

// Edges through pixel centres from vertices far outside the viewport (up to the guard band's
// 16384 px): Embree's float edge tests then carry errors of many sub-pixels, which only the
// covers' margin absorbs.
Scene far(std::uint64_t seed) {
    Rng r = seeded(seed, 10);
    Scene s = pixelSpace(r, 2, 5);
    background(s, r);
    const int count = r.integer(1, 6);
    for (int k = 0; k < count; ++k) {
        // A line through a pixel centre in an integer pixel direction, its end points far away.
        const glm::dvec2 c{r.integer(0, s.camera.width - 1) + 0.5,
                           r.integer(0, s.camera.height - 1) + 0.5};
        glm::dvec2 d{double(r.integer(-8, 8)), double(r.integer(-8, 8))};
        if (d == glm::dvec2(0.0)) d = glm::dvec2(1, 0);
        const double reach = 16000.0 / std::max(std::abs(d.x), std::abs(d.y));
        const double t0 = -std::floor(r.range(0.1, 1.0) * reach),
                     t1 = std::floor(r.range(0.1, 1.0) * reach);
        const glm::dvec2 a = c + t0 * d, b = c + t1 * d;
        // The third vertex: off the line by a few pixels near the viewport (a sliver), or far.
        const glm::dvec2 n(-d.y, d.x);
        const double off = r.chance(0.5) ? r.integer(1, 6) : r.integer(100, 8000);
        const double along = r.range(-0.5, 0.5), side = r.chance(0.5) ? off : -off;
        const glm::dvec2 e = c + along * (b - a) + side * glm::normalize(n);
        const glm::vec3 va{float(a.x), float(a.y), dyadicDepth(r)};
        const glm::vec3 vb{float(b.x), float(b.y), dyadicDepth(r)};
        addLoneTriangle(s, r, va, vb, {onGrid(e.x), onGrid(e.y), dyadicDepth(r)}, CullMode::None);
    }
    return s;
}

// The bound's worst case: the widest viewport (16384 px), one or two rows high, and edges through
// its pixel centres from vertices out to the guard band on both axes, so that the vertices' and
// the centres' distances, and Embree's rounding with them, are as large as they get.
Scene widest(std::uint64_t seed) {
    Rng r = seeded(seed, 11);
    Scene s = pixelSpace(limits::kMaxViewport, r.integer(1, 2));
    background(s, r);
    const int count = r.integer(1, 4);
    for (int k = 0; k < count; ++k) {
        const glm::dvec2 c{r.integer(0, s.camera.width - 1) + 0.5,
                           r.integer(0, s.camera.height - 1) + 0.5};
        glm::dvec2 d{double(r.integer(-64, 64)), double(r.integer(-64, 64))};
        if (d == glm::dvec2(0.0)) d = glm::dvec2(1, 1);
        // Steps along d from c that keep x in [-16000, 32000] and y in [-16000, 16000].
        const auto reach = [&](double sign) {
            double t = 1e9;
            if (d.x != 0)
                t = std::min(t, ((sign * d.x > 0 ? 32000.0 : -16000.0) - c.x) / (sign * d.x));
            if (d.y != 0)
                t = std::min(t, ((sign * d.y > 0 ? 16000.0 : -16000.0) - c.y) / (sign * d.y));
            return std::floor(t * r.range(0.5, 1.0));
        };
        const glm::dvec2 a = c - reach(-1.0) * d, b = c + reach(1.0) * d;
        const glm::dvec2 n = glm::normalize(glm::dvec2(-d.y, d.x));
        const double off = r.chance(0.5) ? r.integer(1, 4) : r.integer(100, 12000);
        const double along = r.range(-0.3, 0.3), side = r.chance(0.5) ? off : -off;
        const glm::dvec2 e = glm::clamp(c + along * (b - a) + side * n, glm::dvec2(-16000.0),
                                        glm::dvec2(32000.0, 16000.0));
        const glm::vec3 va{float(a.x), float(a.y), dyadicDepth(r)};
        const glm::vec3 vb{float(b.x), float(b.y), dyadicDepth(r)};
        addLoneTriangle(s, r, va, vb, {onGrid(e.x), onGrid(e.y), dyadicDepth(r)}, CullMode::None);
    }
    return s;
}

// A texture of the textured families: a generated pattern, or random codes of any size up to
// 32 x 32 (non-powers of two, one texel), with or without its chain.
std::shared_ptr<const Texture> randomTexture(Rng& r) {
    if (r.chance(0.5)) {
        const TexturePattern p = r.pick(std::array<TexturePattern, 3>{
            TexturePattern::Checker, TexturePattern::Smoke, TexturePattern::Leaf});
        return generateTexture(p, r.integer(1, 32), std::uint32_t(r.integer(0, 1000)),
                               r.integer(1, 8));
    }
    const int w = r.integer(1, 32), h = r.integer(1, 32);
    std::vector<std::uint8_t> codes(std::size_t(w) * std::size_t(h) * 4);
    const bool opaque = r.chance(0.3);
    for (std::size_t i = 0; i < codes.size(); ++i)
        codes[i] = opaque && i % 4 == 3 ? 255 : std::uint8_t(r.integer(0, 255));
    const TexelFormat format = r.chance(0.5) ? TexelFormat::Srgb8 : TexelFormat::Unorm8;
    return std::make_shared<const Texture>(
        Texture::fromCodes(w, h, format, std::move(codes), r.chance(0.8)));
}

Sampler randomSampler(Rng& r) {
    Sampler s;
    s.magFilter = r.chance(0.7) ? TexelFilter::Linear : TexelFilter::Nearest;
    s.minFilter = r.chance(0.7) ? TexelFilter::Linear : TexelFilter::Nearest;
    s.mipmapMode = r.chance(0.7) ? MipmapMode::Linear : MipmapMode::Nearest;
    const std::array<WrapMode, 3> wraps{WrapMode::Repeat, WrapMode::MirroredRepeat,
                                        WrapMode::ClampToEdge};
    s.wrapU = r.pick(wraps);
    s.wrapV = r.pick(wraps);
    if (r.chance(0.2)) s.lodBias = float(r.range(-2, 2));
    if (r.chance(0.1)) s.maxLod = float(r.range(0, 3));
    return s;
}

// A metallic-roughness texture of random linear codes, its roughness (green) within [0.7, 1]:
// the lit oracle's bound holds for a GGX lobe no sharper than roughness 0.49 (its factor is at
// least 0.7), where a normal's rounding moves the lobe by a few 1e-6.
std::shared_ptr<const Texture> randomMetallicRoughness(Rng& r) {
    const int w = r.integer(1, 16), h = r.integer(1, 16);
    std::vector<std::uint8_t> codes(std::size_t(w) * std::size_t(h) * 4);
    for (std::size_t i = 0; i < codes.size(); i += 4) {
        codes[i] = std::uint8_t(r.integer(0, 255));
        codes[i + 1] = std::uint8_t(r.integer(179, 255));
        codes[i + 2] = std::uint8_t(r.integer(0, 255));
        codes[i + 3] = 255;
    }
    return std::make_shared<const Texture>(
        Texture::fromCodes(w, h, TexelFormat::Unorm8, std::move(codes), r.chance(0.8)));
}

// Texture coordinates for a quad's four corners (a, b in {0, 1}): an origin and a scale, |uv|
// <= 4 after a transform where `transformed` (oracle_check.cpp's bound assumes that range).
std::array<glm::vec2, 4> randomUvs(Rng& r, bool transformed) {
    // |offset| <= 0.5 plus |scale| <= 1.2 times |uv| <= 2 each way, rotated.
    const double uvScale = std::exp(r.range(std::log(0.05), std::log(transformed ? 1.0 : 3.0)));
    const glm::dvec2 uv0{r.range(-1, 1), r.range(-1, 1)};
    std::array<glm::vec2, 4> uv;
    for (int k = 0; k < 4; ++k) {
        const double a = k == 1 || k == 2 ? 1 : 0, b = k >= 2 ? 1 : 0;
        uv[std::size_t(k)] = glm::vec2(uv0 + uvScale * glm::dvec2(a, b));
    }
    return uv;
}

// Textured triangles and quads, unlit or lit (Lambert, or physically based with a
// metallic-roughness texture), blended, alpha-tested or opaque, some with an emissive texture,
// some reading a second coordinate set, from a pixel to larger than the viewport, under
// perspective (helper lanes extrapolate a non-linear uv) and orthographic cameras, some across
// the near plane, with texture coordinates up to +-4 (every wrap mode) and minified to past the
// last level.
Scene textured(std::uint64_t seed) {
    Rng r = seeded(seed, 12);
    Scene s;
    s.camera.explicitMatrices = true;
    s.camera.width = r.integer(1, 40);
    s.camera.height = r.integer(1, 40);
    const bool perspectiveCamera = r.chance(0.7);
    const float nearPlane = float(r.range(0.1, 1.0)), farPlane = float(r.range(4.0, 40.0));
    const float f = float(1.0 / std::tan(r.range(0.3, 1.2)));
    if (perspectiveCamera)
        s.camera.clipFromView =
            perspective(f * float(s.camera.height) / float(s.camera.width), f, nearPlane, farPlane);
    const bool lit = r.chance(0.3);
    if (lit) {
        s.lights.ambient = glm::vec3(0.2f);
        s.lights.points.push_back({glm::vec3(0.5f, 1.0f, 1.0f), glm::vec3(1.0f), 3.0f, 0.0f});
    }
    background(s, r);
    std::vector<std::shared_ptr<const Texture>> textures(std::size_t(r.integer(1, 3)));
    for (auto& t : textures) t = randomTexture(r);
    const int count = r.integer(1, 12);
    for (int i = 0; i < count; ++i) {
        glm::dvec3 c{r.range(-1, 1), r.range(-1, 1), r.range(-0.9, 0.9)};
        double size = std::exp(r.range(std::log(0.02), std::log(2.0)));
        if (perspectiveCamera) {
            const double z = r.chance(0.1)
                                 ? -r.range(0.0, nearPlane * 1.5)
                                 : -std::exp(r.range(std::log(nearPlane), std::log(farPlane)));
            c = glm::dvec3(c.x * -z / f, c.y * -z / f, z);
            size *= std::max(-z, double(nearPlane)) / f;
        }
        // A quad (two triangles sharing the diagonal) or one triangle, tilted in depth.
        const glm::dvec3 ex{size * r.range(0.3, 1), size * r.range(-0.3, 0.3),
                            size * r.range(-1, 1)};
        const glm::dvec3 ey{size * r.range(-0.3, 0.3), size * r.range(0.3, 1),
                            size * r.range(-1, 1)};
        // Transforms (KHR_texture_transform) keep |uv| <= 4 on either set (randomUvs).
        const bool transformed = r.chance(0.3);
        const std::array<glm::vec2, 4> uv = randomUvs(r, transformed);
        const bool secondSet = r.chance(0.3);
        const std::array<glm::vec2, 4> uv1 = randomUvs(r, transformed);
        Mesh m;
        for (int k = 0; k < 4; ++k) {
            const double a = k == 1 || k == 2 ? 1 : 0, b = k >= 2 ? 1 : 0;
            m.positions.push_back(glm::vec3(c + (a - 0.5) * ex + (b - 0.5) * ey));
            m.uvs.push_back(uv[std::size_t(k)]);
            if (secondSet) m.uvs1.push_back(uv1[std::size_t(k)]);
        }
        m.indices = r.chance(0.7) ? std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}
                                  : std::vector<std::uint32_t>{0, 1, 2};
        const float alpha = r.chance(0.5) ? 1.0f : float(r.range(0.2, 1.0));
        const CullMode cull = mostlyTwoSided(r);
        const bool pbr = lit && r.chance(0.4);
        std::uint32_t material = 0;
        if (pbr) {
            PbrMaterial p;
            p.name = std::to_string(s.materials.size());
            p.color = glm::vec3{float(r.uniform()), float(r.uniform()), float(r.uniform())};
            p.alpha.value = alpha;
            p.cull = cull;
            p.roughness = float(r.range(0.7, 1.0));
            p.metallic = float(r.uniform());
            // Nearest, so that the oracle reads the pipeline's texel (oracle.cpp shadeAt).
            p.metallicRoughnessTexture.texture = randomMetallicRoughness(r);
            p.metallicRoughnessTexture.sampler = randomSampler(r);
            p.metallicRoughnessTexture.sampler.magFilter = TexelFilter::Nearest;
            p.metallicRoughnessTexture.sampler.minFilter = TexelFilter::Nearest;
            p.metallicRoughnessTexture.sampler.mipmapMode = MipmapMode::Nearest;
            p.metallicRoughnessTexture.source = "family textured";
            s.materials.push_back(p);
            material = std::uint32_t(s.materials.size() - 1);
        } else {
            material = lit ? addLambert(s, r, alpha, cull) : addUnlit(s, r, alpha, cull);
        }
        const auto set = [&] { return secondSet && r.chance(0.5) ? 1 : 0; };
        const auto randomTransform = [&] {
            const auto scale = [&] { return float((r.chance(0.5) ? -1 : 1) * r.range(0.5, 1.2)); };
            return UvTransform({float(r.range(-0.5, 0.5)), float(r.range(-0.5, 0.5))},
                               float(r.range(-M_PI, M_PI)), {scale(), scale()});
        };
        std::visit(
            [&]<class M>(M& mat) {
                mat.baseColorTexture.texture =
                    textures[std::size_t(r.integer(0, int(textures.size()) - 1))];
                mat.baseColorTexture.sampler = randomSampler(r);
                mat.baseColorTexture.source = "family textured";
                mat.baseColorTexture.texCoord = set();
                if (transformed) mat.baseColorTexture.transform = randomTransform();
                // An emissive texture times a factor of at most 1 (oracle_check.cpp's slack).
                if (r.chance(0.3)) {
                    mat.emissive =
                        glm::vec3{float(r.uniform()), float(r.uniform()), float(r.uniform())};
                    mat.emissiveTexture.texture =
                        textures[std::size_t(r.integer(0, int(textures.size()) - 1))];
                    mat.emissiveTexture.sampler = randomSampler(r);
                    mat.emissiveTexture.source = "family textured";
                    mat.emissiveTexture.texCoord = set();
                    if (transformed && r.chance(0.5))
                        mat.emissiveTexture.transform = randomTransform();
                }
                if constexpr (std::is_same_v<M, PbrMaterial>) {
                    mat.metallicRoughnessTexture.texCoord = set();
                    if (transformed && r.chance(0.5))
                        mat.metallicRoughnessTexture.transform = randomTransform();
                }
                const int mode = r.integer(0, 3);
                if (mode == 1) {
                    mat.alphaMode = AlphaMode::Mask;
                    mat.alphaCutoff = float(r.range(0.1, 0.9));
                } else if (mode == 2) {
                    mat.alphaMode = AlphaMode::Opaque;
                } else if (mode == 3 && r.chance(0.5)) {
                    mat.alphaCutoff = float(r.range(0.0, 0.5));
                }
            },
            s.materials[material]);
        addObject(s, std::move(m), material);
    }
    return s;
}

constexpr SceneFamily kFamilies[] = {
    {"soup",
     "random triangles of every size and alpha, perspective and orthographic, some lit, "
     "odd resolutions (1x1, 7x1000, 333x217)",
     2500, soup},
    {"grid", "grids with vertices on pixel centres, half sub-pixels and corners, holes, two draws",
     1500, grid},
    {"fan", "fans around a centre on (or half a sub-pixel off) a pixel centre, open and closed",
     1000, fan},
    {"strip", "strips whose edges run along centre rows and columns, under perspective", 1000,
     strip},
    {"boundary", "rectangles and triangles with edges through centres and nothing beyond", 800,
     boundary},
    {"sliver", "slivers, sub-pixel and nearly collinear triangles on the sub-pixel grid", 1200,
     sliver},
    {"clip",
     "triangles across the near and far planes, behind the camera, w near 0, and far "
     "into the guard band",
     1000, clip},
    {"ties", "the same triangle in several draws and twice in one: ties by draw, then primitive",
     600, ties},
    {"deep", "65 to 150 layers, ties among them", 400, deep},
    {"far", "edges through centres from vertices thousands of pixels away", 600, far},
    {"widest", "a 16384 px wide viewport, edges through its centres from the guard band", 300,
     widest},
    {"textured",
     "textured triangles and quads: every filter, wrap and mip mode, KHR_texture_transform, uv up "
     "to +-4, helper lanes under perspective, alpha testing and opaque textures, emissive and "
     "metallic-roughness textures, two coordinate sets, across the near plane",
     600, textured},
};

}  // namespace

std::span<const SceneFamily> sceneFamilies() {
    return kFamilies;
}

}  // namespace oitref::test
