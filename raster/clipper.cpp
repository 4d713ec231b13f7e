#include "clipper.h"

#include "limits.h"

namespace oitref {

namespace {

constexpr int kPlaneCount = 6;

// Signed distance of a clip-space point to plane p; >= 0 is inside.
float planeDistance(const glm::vec4& v, int plane, const GuardBand& band) {
    switch (plane) {
    case 0: return v.w + v.z;            // near: z_ndc >= -1
    case 1: return v.w - v.z;            // far: z_ndc <= 1
    case 2: return band.x * v.w + v.x;   // guard band left
    case 3: return band.x * v.w - v.x;   // guard band right
    case 4: return band.y * v.w + v.y;   // guard band bottom
    default: return band.y * v.w - v.y;  // guard band top
    }
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, float t) {
    ClipVertex r;
    r.clip = a.clip + t * (b.clip - a.clip);
    r.world = a.world + t * (b.world - a.world);
    r.normal = a.normal + t * (b.normal - a.normal);
    r.uv = a.uv + t * (b.uv - a.uv);
    r.viewDepth = a.viewDepth + t * (b.viewDepth - a.viewDepth);
    return r;
}

// The point where edge (in, out) crosses the plane, always computed from the inside vertex
// towards the outside one: the same edge seen from either triangle gives the same bits.
ClipVertex intersect(const ClipVertex& in, float dIn, const ClipVertex& out, float dOut) {
    return lerp(in, out, dIn / (dIn - dOut));
}

}  // namespace

GuardBand GuardBand::forViewport(int width, int height) {
    // x_ndc = band maps to window x = width + margin, and -band to -margin (limits.h).
    const float margin = static_cast<float>(limits::kGuardBandMargin);
    return {1.0f + 2.0f * margin / static_cast<float>(width),
            1.0f + 2.0f * margin / static_cast<float>(height)};
}

bool insideAllPlanes(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                     const GuardBand& band) {
    for (int p = 0; p < kPlaneCount; ++p)
        if (planeDistance(a.clip, p, band) < 0.0f || planeDistance(b.clip, p, band) < 0.0f ||
            planeDistance(c.clip, p, band) < 0.0f)
            return false;
    return true;
}

ClippedPolygon clipTriangle(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                            const GuardBand& band) {
    ClippedPolygon poly;
    poly.vertices[0] = a;
    poly.vertices[1] = b;
    poly.vertices[2] = c;
    poly.count = 3;
    ClippedPolygon next;
    for (int p = 0; p < kPlaneCount && poly.count >= 3; ++p) {
        next.count = 0;
        for (int i = 0; i < poly.count; ++i) {
            if (next.count + 2 > ClippedPolygon::kCapacity) return {};
            const ClipVertex& cur = poly.vertices[i];
            const ClipVertex& nxt = poly.vertices[(i + 1) % poly.count];
            const float dCur = planeDistance(cur.clip, p, band);
            const float dNxt = planeDistance(nxt.clip, p, band);
            if (dCur >= 0.0f) next.vertices[next.count++] = cur;
            if ((dCur >= 0.0f) != (dNxt >= 0.0f)) {
                next.vertices[next.count++] = dCur >= 0.0f ? intersect(cur, dCur, nxt, dNxt)
                                                           : intersect(nxt, dNxt, cur, dCur);
            }
        }
        poly = next;
    }
    if (poly.count < 3) poly.count = 0;
    return poly;
}

}  // namespace oitref
