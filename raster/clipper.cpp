// Sutherland-Hodgman clipping in double against near, far and the guard band, crossings computed
// from the inside vertex, and the guard band's size (clipper.h).
#include "clipper.h"

#include "limits.h"

namespace oitref {

namespace {

constexpr int kPlaneCount = 6;

// Signed distance of a clip-space point to plane p; >= 0 is inside.
double planeDistance(const glm::dvec4& v, int plane, const GuardBand& band) {
    switch (plane) {
    case 0: return v.w + v.z;            // near: z_ndc >= -1
    case 1: return v.w - v.z;            // far: z_ndc <= 1
    case 2: return band.x * v.w + v.x;   // guard band left
    case 3: return band.x * v.w - v.x;   // guard band right
    case 4: return band.y * v.w + v.y;   // guard band bottom
    default: return band.y * v.w - v.y;  // guard band top
    }
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double td) {
    ClipVertex r;
    r.clip = a.clip + td * (b.clip - a.clip);
    const auto t = static_cast<float>(td);  // the attributes are float
    r.world = a.world + t * (b.world - a.world);
    r.normal = a.normal + t * (b.normal - a.normal);
    r.uv = a.uv + t * (b.uv - a.uv);
    r.uv1 = a.uv1 + t * (b.uv1 - a.uv1);
    r.viewDepth = a.viewDepth + t * (b.viewDepth - a.viewDepth);
    return r;
}

// The point where edge (in, out) crosses the plane, always computed from the inside vertex
// towards the outside one: the same edge seen from either triangle gives the same bits.
ClipVertex intersect(const ClipVertex& in, double dIn, const ClipVertex& out, double dOut) {
    return lerp(in, out, dIn / (dIn - dOut));
}

}  // namespace

GuardBand GuardBand::forViewport(int width, int height) {
    // x_ndc = band maps to window x = width + margin, and -band to -margin (limits.h).
    const double margin = limits::kGuardBandMargin;
    return {1.0 + 2.0 * margin / width, 1.0 + 2.0 * margin / height};
}

bool insideAllPlanes(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c,
                     const GuardBand& band) {
    for (int p = 0; p < kPlaneCount; ++p)
        if (planeDistance(a.clip, p, band) < 0.0 || planeDistance(b.clip, p, band) < 0.0 ||
            planeDistance(c.clip, p, band) < 0.0)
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
            const double dCur = planeDistance(cur.clip, p, band);
            const double dNxt = planeDistance(nxt.clip, p, band);
            if (dCur >= 0.0) next.vertices[next.count++] = cur;
            if ((dCur >= 0.0) != (dNxt >= 0.0)) {
                next.vertices[next.count++] =
                    dCur >= 0.0 ? intersect(cur, dCur, nxt, dNxt) : intersect(nxt, dNxt, cur, dCur);
            }
        }
        poly = next;
    }
    if (poly.count < 3) poly.count = 0;
    return poly;
}

}  // namespace oitref
