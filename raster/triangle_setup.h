// Triangle setup: perspective divide, viewport transform, snapping to 8 sub-pixel bits, facing
// and culling, and the edge functions with the top-left fill rule. Emits what the tile
// rasterizer walks: integer edge equations plus the planes of depth and 1/w and the vertex
// attributes for perspective-correct interpolation.
#pragma once

#include "clipper.h"
#include "limits.h"

#include "shading/fragment.h"
#include "shading/material.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <optional>

namespace oitref {

// Edge function E(X, Y) = a * X + b * Y + c over sub-pixel coordinates; a sample is inside when
// E + bias >= 0, where bias is 0 on top and left edges and -1 elsewhere (the fill rule).
// a and b are coordinate differences, which fit 32 bits (limits::kDeltaBits).
struct EdgeEquation {
    std::int64_t c = 0;
    std::int32_t a = 0, b = 0;
    std::int64_t at(std::int64_t x, std::int64_t y) const {
        return std::int64_t{a} * x + std::int64_t{b} * y + c;
    }
};
static_assert(limits::kDeltaBits < 32, "edge coefficients must fit std::int32_t");

// A set-up triangle as the tiles read it, kept small: a frame holds one per triangle.
struct SetupTriangle {
    // edge[i] is opposite vertex i: edge[i].at(p) / area2 is vertex i's barycentric at p.
    std::array<EdgeEquation, 3> edge{};
    std::array<std::int8_t, 3> bias{};  // fill-rule bias of each edge: 0 or -1
    // Snapped window coordinates of the vertices in sub-pixels (edge order). The ground truth
    // traces exactly this triangle (docs/reference.md); |x|, |y| < 2^23 (limits.h).
    std::array<std::int32_t, 3> x{}, y{};
    bool frontFacing = true;
    std::int64_t area2 = 0;  // twice the area, in sub-pixels squared, > 0
    // Inclusive pixel range whose centres the triangle's bounding box contains, inside the
    // viewport.
    int minX = 0, minY = 0, maxX = -1, maxY = -1;
    // Per-vertex values, in the order of the edges (vertices may be swapped for the winding).
    std::array<float, 3> windowDepth{};
    std::array<float, 3> invW{};
    std::array<glm::vec3, 3> world{}, normal{};
    std::array<glm::vec2, 3> uv{}, uv1{};  // the two texture coordinate sets
    std::array<float, 3> viewDepth{};
    std::uint32_t drawIndex = 0, primitiveIndex = 0, materialIndex = 0, objectId = 0;
};

// The fill-rule test of one sample (sub-pixel coordinates): fills e with the unbiased edge
// values and returns whether t owns the sample. The tile rasterizer evaluates the same test
// incrementally; the ground truth calls this one.
inline bool ownsSample(const SetupTriangle& t, std::int64_t px, std::int64_t py,
                       std::int64_t e[3]) {
    bool covered = true;
    for (int k = 0; k < 3; ++k) {
        e[k] = t.edge[k].at(px, py);
        covered &= e[k] + t.bias[k] >= 0;
    }
    return covered;
}

// Perspective-correct barycentric weights (m0, m1, m2) of `t`'s vertices, and the attributes at
// screen-space barycentrics (l1, l2) of vertices 1
// and 2 (the edge values over twice the area). The rasterizer and the ground truth both call
// it, so that equal samples get bit-identical FragmentInputs.
inline glm::vec3 perspectiveWeights(const SetupTriangle& t, float l1, float l2) {
    const float w1 = l1 * t.invW[1], w2 = l2 * t.invW[2];
    const float w0 = (1.0f - l1 - l2) * t.invW[0];
    const float inv = 1.0f / (w0 + w1 + w2);
    const float m1 = w1 * inv, m2 = w2 * inv;
    return {1.0f - m1 - m2, m1, m2};
}

// The view depth alone, with the bits interpolateAttributes gives it.
inline float interpolateViewDepth(const SetupTriangle& t, float l1, float l2) {
    const glm::vec3 m = perspectiveWeights(t, l1, l2);
    return m[0] * t.viewDepth[0] + m[1] * t.viewDepth[1] + m[2] * t.viewDepth[2];
}

inline void interpolateAttributes(const SetupTriangle& t, float l1, float l2, FragmentInput& in) {
    const glm::vec3 m = perspectiveWeights(t, l1, l2);
    const float m0 = m[0], m1 = m[1], m2 = m[2];
    in.worldPosition = m0 * t.world[0] + m1 * t.world[1] + m2 * t.world[2];
    in.normal = m0 * t.normal[0] + m1 * t.normal[1] + m2 * t.normal[2];
    in.uv = m0 * t.uv[0] + m1 * t.uv[1] + m2 * t.uv[2];
    in.uv1 = m0 * t.uv1[0] + m1 * t.uv1[1] + m2 * t.uv1[2];
    in.viewDepth = m0 * t.viewDepth[0] + m1 * t.viewDepth[1] + m2 * t.viewDepth[2];
}

// Texture coordinate set `set` (0 or 1) of `t`'s vertices.
inline const std::array<glm::vec2, 3>& uvSet(const SetupTriangle& t, int set) {
    return set == 0 ? t.uv : t.uv1;
}

// Texture coordinate set `set` of `t` at the centre of pixel (x, y), covered or not: what a
// helper invocation of a 2x2 quad interpolates, the triangle's planes extrapolated. The
// operations of the row loop (RowPlane: the exact edge value rounded once to float, times 1 /
// area) and of interpolateAttributes, so that a covered pixel's value has the bits of its
// fragment's uv (uv1).
inline glm::vec2 uvAtPixel(const SetupTriangle& t, int set, int x, int y) {
    const std::int64_t px = std::int64_t{x} * limits::kSubPixelScale + limits::kHalfPixel;
    const std::int64_t py = std::int64_t{y} * limits::kSubPixelScale + limits::kHalfPixel;
    const float invArea = 1.0f / static_cast<float>(t.area2);
    const float l1 = static_cast<float>(t.edge[1].at(px, py)) * invArea;
    const float l2 = static_cast<float>(t.edge[2].at(px, py)) * invArea;
    const glm::vec3 m = perspectiveWeights(t, l1, l2);
    const std::array<glm::vec2, 3>& uv = uvSet(t, set);
    return m[0] * uv[0] + m[1] * uv[1] + m[2] * uv[2];
}

// Set `set` at the four pixel centres of the quad of `pixel` (shading/quad.h): what the
// rasterizer and the reference both give a material that takes derivatives.
inline QuadValues<glm::vec2> quadUv(const SetupTriangle& t, int set, glm::ivec2 pixel) {
    const int x = pixel.x & ~1, y = pixel.y & ~1;
    return {{uvAtPixel(t, set, x, y), uvAtPixel(t, set, x + 1, y), uvAtPixel(t, set, x, y + 1),
             uvAtPixel(t, set, x + 1, y + 1)}};
}

// The quads of the sets `material`'s textures read, into `in` (readsUvSet).
template <class M> void fillQuads(const M& material, const SetupTriangle& t, FragmentInput& in) {
    if (readsUvSet(material, 0)) in.uvQuad = quadUv(t, 0, in.pixel);
    if (readsUvSet(material, 1)) in.uv1Quad = quadUv(t, 1, in.pixel);
}

// The attributes of fragments j < n of a row at screen-space barycentrics l1[j], l2[j], one
// array per value, in loops the compiler vectorizes: interpolateAttributes' operations in its
// order, so its bits.
struct AttributeRow {
    static constexpr int kValues = 9;  // world position, normal, uv, view depth
    float m0[limits::kTileSize], m1[limits::kTileSize], m2[limits::kTileSize];
    float value[kValues][limits::kTileSize];

    void interpolate(const SetupTriangle& t, const float* l1, const float* l2, int n) {
        for (int j = 0; j < n; ++j) {
            const glm::vec3 m = perspectiveWeights(t, l1[j], l2[j]);
            m0[j] = m[0];
            m1[j] = m[1];
            m2[j] = m[2];
        }
        const float vertex[kValues][3] = {{t.world[0].x, t.world[1].x, t.world[2].x},
                                          {t.world[0].y, t.world[1].y, t.world[2].y},
                                          {t.world[0].z, t.world[1].z, t.world[2].z},
                                          {t.normal[0].x, t.normal[1].x, t.normal[2].x},
                                          {t.normal[0].y, t.normal[1].y, t.normal[2].y},
                                          {t.normal[0].z, t.normal[1].z, t.normal[2].z},
                                          {t.uv[0].x, t.uv[1].x, t.uv[2].x},
                                          {t.uv[0].y, t.uv[1].y, t.uv[2].y},
                                          {t.viewDepth[0], t.viewDepth[1], t.viewDepth[2]}};
        for (int a = 0; a < kValues; ++a) {
            const float v0 = vertex[a][0], v1 = vertex[a][1], v2 = vertex[a][2];
            float* out = value[a];
            for (int j = 0; j < n; ++j) out[j] = m0[j] * v0 + m1[j] * v1 + m2[j] * v2;
        }
    }
    // Fragment j's interpolated inputs.
    void input(int j, FragmentInput& in) const {
        in.worldPosition = {value[0][j], value[1][j], value[2][j]};
        in.normal = {value[3][j], value[4][j], value[5][j]};
        in.uv = {value[6][j], value[7][j]};
        in.viewDepth = value[8][j];
    }
    // Fragment j's second texture coordinate set, with interpolateAttributes' bits: only a
    // material that reads it pays for it.
    glm::vec2 uv1(const SetupTriangle& t, int j) const {
        return m0[j] * t.uv1[0] + m1[j] * t.uv1[1] + m2[j] * t.uv1[2];
    }
};

// The first pixel whose centre lies at or after the sub-pixel coordinate v, and the last whose
// centre lies at or before it (pixel i's centre is at i * 256 + 128; exact for negative v too).
inline std::int64_t firstPixelAtOrAfter(std::int64_t v) {
    const std::int64_t s = limits::kSubPixelScale, n = v - limits::kHalfPixel;
    return n >= 0 ? (n + s - 1) / s : -((-n) / s);
}
inline std::int64_t lastPixelAtOrBefore(std::int64_t v) {
    const std::int64_t s = limits::kSubPixelScale, n = v - limits::kHalfPixel;
    return n >= 0 ? n / s : -((-n + s - 1) / s);
}

// The window depth at screen-space barycentrics (l1, l2) of vertices 1 and 2: the plane through
// the vertex depths z0, z0 + dz1, z0 + dz2, in float, clamped to [0, 1]. Rounding can take a
// sample on an edge a few ulps outside the range of the vertex depths (below 0 beside a vertex
// at depth 0), and depth keys order as unsigned integers only in [0, 1] (the A-buffer's links,
// the ground truth's sort). The rasterizer's row loop and the ground truth both call it.
inline float planeDepth(float z0, float dz1, float dz2, float l1, float l2) {
    return std::clamp(z0 + l1 * dz1 + l2 * dz2, 0.0f, 1.0f);
}

// What became of a triangle handed to setup.
enum class SetupOutcome { Emitted, Culled, Degenerate, OutsideViewport };

// Snaps a window coordinate (pixels) to sub-pixels.
std::int64_t snapToSubPixel(double windowCoord);

// Sets up one clipped triangle. `face` is the facing rule of its material. Returns the outcome
// and fills `out` when it is Emitted.
SetupOutcome setupTriangle(const ClipVertex& v0, const ClipVertex& v1, const ClipVertex& v2,
                           int width, int height, CullMode cull, SetupTriangle& out);

}  // namespace oitref
