// The brute-force oracle (oracle.h). Per draw and primitive: the vertex transform, clipping and
// snapping of the documented conventions, in double; per fan triangle and pixel centre: the
// fill rule stated as a nudge of the sample by (e, e^2), exact depths, shading through the
// material callback; per pixel: a sort and a double composite; and the edge-ambiguous mask by
// its definition, each boundary edge against each pixel's square.
#include "oracle.h"

#include "tests/support/texture_oracle.h"

#include "raster/limits.h"
#include "shading/material.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>

namespace oitref::test {

namespace {

struct Vertex {
    glm::dvec4 clip{0.0};
    glm::dvec3 world{0.0}, normal{0.0};
    std::array<glm::dvec2, kUvSets> uv{};  // the two texture coordinate sets
    double viewDepth = 0;
};

Vertex mix(const Vertex& a, const Vertex& b, double t) {
    return {a.clip + t * (b.clip - a.clip),
            a.world + t * (b.world - a.world),
            a.normal + t * (b.normal - a.normal),
            {a.uv[0] + t * (b.uv[0] - a.uv[0]), a.uv[1] + t * (b.uv[1] - a.uv[1])},
            a.viewDepth + t * (b.viewDepth - a.viewDepth)};
}

// The six clip planes in the documented order, >= 0 inside: near, far, then the guard band's
// left, right, bottom and top, which lies 16384 px (limits::kGuardBandMargin) outside the
// viewport on each side.
double planeDistance(const glm::dvec4& c, int plane, double gx, double gy) {
    switch (plane) {
    case 0: return c.w + c.z;
    case 1: return c.w - c.z;
    case 2: return gx * c.w + c.x;
    case 3: return gx * c.w - c.x;
    case 4: return gy * c.w + c.y;
    default: return gy * c.w - c.y;
    }
}

// Sutherland-Hodgman per plane; a polygon that would outgrow 12 vertices (only rounding can
// make one) is dropped, as the documentation says.
std::vector<Vertex> clipPolygon(std::vector<Vertex> poly, double gx, double gy) {
    for (int plane = 0; plane < 6 && poly.size() >= 3; ++plane) {
        std::vector<Vertex> next;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            if (next.size() + 2 > 12) return {};
            const Vertex &cur = poly[i], &nxt = poly[(i + 1) % poly.size()];
            const double dc = planeDistance(cur.clip, plane, gx, gy);
            const double dn = planeDistance(nxt.clip, plane, gx, gy);
            if (dc >= 0) next.push_back(cur);
            if ((dc >= 0) != (dn >= 0)) {
                // From the inside vertex towards the outside one.
                const Vertex& in = dc >= 0 ? cur : nxt;
                const Vertex& out = dc >= 0 ? nxt : cur;
                const double din = dc >= 0 ? dc : dn, dout = dc >= 0 ? dn : dc;
                next.push_back(mix(in, out, din / (din - dout)));
            }
        }
        poly = std::move(next);
    }
    if (poly.size() < 3) poly.clear();
    return poly;
}

struct Snapped {
    std::int64_t x = 0, y = 0;  // sub-pixels
    double depth = 0;           // window depth, rounded to float as the convention says
    double invW = 0;
    bool valid = false;  // w > 0: a triangle with a vertex at w <= 0 is dropped
    Vertex v;
};

std::int64_t snapCoordinate(double window) {
    const double limit = limits::kGuardBandLimit;
    return std::int64_t(
        std::nearbyint(std::clamp(window, -limit, limit) * double(limits::kSubPixelScale)));
}

Snapped snap(const Vertex& v, int width, int height) {
    Snapped s;
    if (!(v.clip.w > 0)) return s;
    s.valid = true;
    const double iw = 1.0 / v.clip.w;
    s.x = snapCoordinate((v.clip.x * iw * 0.5 + 0.5) * width);
    s.y = snapCoordinate((0.5 - v.clip.y * iw * 0.5) * height);
    s.depth = double(float(std::clamp(v.clip.z * iw * 0.5 + 0.5, 0.0, 1.0)));
    s.invW = iw;
    s.v = v;
    return s;
}

struct FanTriangle {
    std::array<Snapped, 3> v;  // ordered so that the area below is positive
    std::int64_t area2 = 0;
    bool front = true;
    std::uint32_t draw = 0, primitive = 0, objectId = 0;
    int fan = 0;
    const Material* material = nullptr;
    // The oracle's levels of its material's texture in each role (TextureRole order), if any.
    std::array<const std::vector<OracleLevel>*, 3> levels{};
};

// The oracle's levels of each texture of a frame, built once.
using LevelCache = std::map<const Texture*, std::vector<OracleLevel>>;

std::int64_t cross(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by) {
    return ax * by - ay * bx;
}

// The edge function of edge (a, b) at p: positive on the side where the triangle's third vertex
// lies, given the positive orientation.
std::int64_t edgeAt(const Snapped& a, const Snapped& b, std::int64_t px, std::int64_t py) {
    return cross(b.x - a.x, b.y - a.y, px - a.x, py - a.y);
}

// Whether p, nudged by (e, e^2) for an infinitesimal e > 0, lies inside edge (a, b): on the
// edge itself that is the sign of the edge function's x slope, or of its y slope where the x
// slope is 0.
bool insideNudged(const Snapped& a, const Snapped& b, std::int64_t px, std::int64_t py) {
    const std::int64_t e = edgeAt(a, b, px, py);
    if (e != 0) return e > 0;
    const std::int64_t slopeX = -(b.y - a.y), slopeY = b.x - a.x;
    return slopeX != 0 ? slopeX > 0 : slopeY > 0;
}

// The pixel centres the triangle's bounding box holds inside the viewport (inclusive), empty
// when first > last.
struct PixelRange {
    std::int64_t x0, x1, y0, y1;
};

std::int64_t firstCentreAtOrAfter(std::int64_t v) {
    const std::int64_t s = limits::kSubPixelScale;
    std::int64_t i = (v - limits::kHalfPixel) / s - 1;
    while (i * s + limits::kHalfPixel < v) ++i;
    return i;
}
std::int64_t lastCentreAtOrBefore(std::int64_t v) {
    const std::int64_t s = limits::kSubPixelScale;
    std::int64_t i = (v - limits::kHalfPixel) / s + 1;
    while (i * s + limits::kHalfPixel > v) --i;
    return i;
}

PixelRange centresIn(std::int64_t x0, std::int64_t x1, std::int64_t y0, std::int64_t y1, int width,
                     int height) {
    return {std::max<std::int64_t>(0, firstCentreAtOrAfter(x0)),
            std::min<std::int64_t>(width - 1, lastCentreAtOrBefore(x1)),
            std::max<std::int64_t>(0, firstCentreAtOrAfter(y0)),
            std::min<std::int64_t>(height - 1, lastCentreAtOrBefore(y1))};
}

PixelRange centresOf(const FanTriangle& t, int width, int height) {
    const auto [xmin, xmax] = std::minmax({t.v[0].x, t.v[1].x, t.v[2].x});
    const auto [ymin, ymax] = std::minmax({t.v[0].y, t.v[1].y, t.v[2].y});
    return centresIn(xmin, xmax, ymin, ymax, width, height);
}

// Every triangle the rasterizer sets up, in its own terms: transformed, clipped, fanned from
// the polygon's first vertex, snapped, oriented, culled; those whose bounding box holds no
// pixel centre of the viewport are left out, as the documentation says.
std::vector<FanTriangle> setUp(const FrameInput& input, LevelCache& levels) {
    const View& view = input.view;
    const double gx = 1.0 + 2.0 * limits::kGuardBandMargin / view.width;
    const double gy = 1.0 + 2.0 * limits::kGuardBandMargin / view.height;
    std::vector<FanTriangle> out;
    for (std::uint32_t d = 0; d < input.draws.size(); ++d) {
        const Draw& draw = input.draws[d];
        const Mesh& mesh = *draw.mesh;
        const Material& material = input.materials[draw.materialIndex];
        const CullMode cull = base(material).cull;
        const glm::dmat4 world(draw.worldFromObject), viewFromWorld(view.viewFromWorld);
        const glm::dmat4 clipFromObject = glm::dmat4(view.clipFromView) * (viewFromWorld * world);
        const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(world)));
        for (std::uint32_t p = 0; p < mesh.triangleCount(); ++p) {
            std::vector<Vertex> poly(3);
            bool finite = true;
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t i = mesh.indices[3 * p + std::size_t(k)];
                const glm::dvec4 position(glm::dvec3(mesh.positions[i]), 1.0);
                Vertex& v = poly[std::size_t(k)];
                v.clip = clipFromObject * position;
                v.world = glm::dvec3(world * position);
                v.viewDepth = -(viewFromWorld * world * position).z;
                if (!mesh.normals.empty()) v.normal = normalMatrix * glm::dvec3(mesh.normals[i]);
                if (!mesh.uvs.empty()) v.uv[0] = glm::dvec2(mesh.uvs[i]);
                if (!mesh.uvs1.empty()) v.uv[1] = glm::dvec2(mesh.uvs1[i]);
                for (int c = 0; c < 4; ++c) finite &= std::isfinite(v.clip[c]);
            }
            if (!finite) continue;
            if (mesh.normals.empty()) {
                const glm::dvec3 n =
                    glm::cross(poly[1].world - poly[0].world, poly[2].world - poly[0].world);
                for (Vertex& v : poly) v.normal = n;
            }
            poly = clipPolygon(std::move(poly), gx, gy);
            std::vector<Snapped> snapped;
            for (const Vertex& v : poly) snapped.push_back(snap(v, view.width, view.height));
            for (std::size_t i = 1; i + 1 < snapped.size(); ++i) {
                FanTriangle t;
                t.v = {snapped[0], snapped[i], snapped[i + 1]};
                if (!t.v[0].valid || !t.v[1].valid || !t.v[2].valid) continue;
                t.area2 = cross(t.v[1].x - t.v[0].x, t.v[1].y - t.v[0].y, t.v[2].x - t.v[0].x,
                                t.v[2].y - t.v[0].y);
                if (t.area2 == 0) continue;
                // Window y points down: counter-clockwise in NDC is a negative area here.
                t.front = t.area2 < 0;
                if ((cull == CullMode::Back && !t.front) || (cull == CullMode::Front && t.front))
                    continue;
                if (t.area2 < 0) {
                    std::swap(t.v[1], t.v[2]);
                    t.area2 = -t.area2;
                }
                t.draw = d;
                t.primitive = p;
                t.objectId = draw.objectId;
                t.fan = int(i - 1);
                t.material = &material;
                forEachTexture(material, [&](TextureRole role, const TextureSlot& slot) {
                    auto it = levels.find(slot.texture.get());
                    if (it == levels.end())
                        it = levels.emplace(slot.texture.get(), oracleLevels(*slot.texture)).first;
                    t.levels[std::size_t(role)] = &it->second;
                });
                const PixelRange r = centresOf(t, view.width, view.height);
                if (r.x0 > r.x1 || r.y0 > r.y1) continue;
                out.push_back(t);
            }
        }
    }
    return out;
}

// Texture coordinate set `set` of `t` at the centre of pixel (x, y), covered or not (a helper
// lane's), perspective-correct in double.
glm::dvec2 uvAt(const FanTriangle& t, int set, std::int64_t x, std::int64_t y) {
    const std::int64_t px = x * limits::kSubPixelScale + limits::kHalfPixel;
    const std::int64_t py = y * limits::kSubPixelScale + limits::kHalfPixel;
    glm::dvec3 m(0.0);
    for (std::size_t k = 0; k < 3; ++k)
        m[int(k)] = double(edgeAt(t.v[(k + 1) % 3], t.v[(k + 2) % 3], px, py)) / double(t.area2) *
                    t.v[k].invW;
    m /= m[0] + m[1] + m[2];
    const std::size_t k = std::size_t(set);
    return m[0] * t.v[0].v.uv[k] + m[1] * t.v[1].v.uv[k] + m[2] * t.v[2].v.uv[k];
}

// The texel of texture `slot` (its oracle levels `levels`) at pixel (x, y), from the documented
// contract (docs/pipeline.md "Quads and derivatives"): the slot's coordinate set at the centres
// of the pixel's 2x2 quad, mapped by the texture's transform, the coarse derivatives TR - TL and
// BL - TL, the sampler of the texture oracle. `ambiguous` is set where float and double may
// decide a discontinuity apart: a level choice, a nearest texel whose coordinate lies within
// 1e-3 texel of a texel edge.
glm::dvec4 oracleTexel(const FanTriangle& t, const TextureSlot& slot,
                       const std::vector<OracleLevel>& levels, int x, int y, bool& ambiguous) {
    // KHR_texture_transform's translation * rotation * scale, in double: a rotation by
    // `rotation` counter-clockwise in UV space, whose v axis points down (KhronosGroup/glTF
    // issue #1563: what a clockwise rotation is in a v-up space).
    const UvTransform& m = slot.transform;
    const double c = std::cos(double(m.rotation())), sn = std::sin(double(m.rotation()));
    const auto uvAtTransformed = [&](std::int64_t px, std::int64_t py) {
        const glm::dvec2 uv = uvAt(t, slot.texCoord, px, py) * glm::dvec2(m.scale());
        return glm::dvec2(m.offset()) + glm::dvec2(c * uv.x + sn * uv.y, -sn * uv.x + c * uv.y);
    };
    const std::int64_t qx = x & ~1, qy = y & ~1;
    const glm::dvec2 tl = uvAtTransformed(qx, qy), tr = uvAtTransformed(qx + 1, qy),
                     bl = uvAtTransformed(qx, qy + 1);
    const glm::vec2 st(uvAtTransformed(x, y));
    const glm::vec2 dx(tr - tl), dy(bl - tl);
    const double lambda = oracleLod(levels[0], slot.sampler, dx, dy);
    bool skip = false;
    const glm::dvec4 texel = oracleSample(levels, slot.sampler, st, lambda, skip);
    ambiguous |= skip;
    // The levels the sample reads (texture_oracle.h's selection), for a nearest filter's edges.
    const Sampler& s = slot.sampler;
    const bool magnified = lambda <= 0.0;
    const double d = std::clamp(lambda, 0.0, double(levels.size() - 1));
    std::size_t first = 0, last = 0;
    if (!magnified && s.mipmapMode == MipmapMode::Nearest)
        first = last = std::size_t(std::ceil(d + 0.5) - 1.0);
    else if (!magnified)
        first = std::size_t(std::floor(d)), last = std::min(first + 1, levels.size() - 1);
    if ((magnified ? s.magFilter : s.minFilter) == TexelFilter::Nearest)
        for (std::size_t l = first; l <= last; ++l) {
            const double u = double(st.x) * levels[l].w, v = double(st.y) * levels[l].h;
            ambiguous |= std::abs(u - std::round(u)) < 1e-3 || std::abs(v - std::round(v)) < 1e-3;
        }
    return texel;
}

// The surface of `t` at pixel (x, y), whose centre it covers, with edge values e (e[i] is the
// value of the edge opposite vertex i, so that e[i] / area2 is vertex i's barycentric).
// Returns false when the material discards it. A textured material is shaded by its untextured
// copy with the oracle's texel folded into the colour, and its alpha, alpha mode and cutoff
// applied here; `ambiguous` is set where the texture or the alpha test decide within rounding.
bool shadeAt(const FanTriangle& t, int x, int y, const std::array<std::int64_t, 3>& e,
             const FrameInput& input, const glm::vec3& eye, bool allOpaque, OracleSurface& s,
             bool& ambiguous) {
    const double area = double(t.area2);
    const glm::dvec3 b = glm::dvec3(static_cast<double>(e[0]), static_cast<double>(e[1]),
                                    static_cast<double>(e[2])) /
                         area;
    const double depth = b[0] * t.v[0].depth + b[1] * t.v[1].depth + b[2] * t.v[2].depth;
    glm::dvec3 m(b[0] * t.v[0].invW, b[1] * t.v[1].invW, b[2] * t.v[2].invW);
    m /= m[0] + m[1] + m[2];
    const auto attribute = [&](auto field) {
        return m[0] * field(t.v[0].v) + m[1] * field(t.v[1].v) + m[2] * field(t.v[2].v);
    };
    FragmentInput in;
    in.pixel = {x, y};
    in.windowDepth = float(depth);
    in.viewDepth = float(attribute([](const Vertex& v) { return v.viewDepth; }));
    in.worldPosition = glm::vec3(attribute([](const Vertex& v) { return v.world; }));
    in.normal = glm::vec3(attribute([](const Vertex& v) { return v.normal; }));
    in.uv = glm::vec2(attribute([](const Vertex& v) { return v.uv[0]; }));
    in.uv1 = glm::vec2(attribute([](const Vertex& v) { return v.uv[1]; }));
    in.frontFacing = t.front;
    in.drawIndex = t.draw;
    in.primitiveIndex = t.primitive;
    in.objectId = t.objectId;
    in.eye = eye;
    ShadedFragment f;
    const MaterialBase& mb = base(*t.material);
    if (!textured(*t.material)) {
        f = shade(*t.material, in, *input.lights, eye);
    } else {
        // Each texture's texel folded into the factors it multiplies (glTF 2.0 "Materials").
        glm::dvec4 texel[3] = {glm::dvec4(1.0), glm::dvec4(1.0), glm::dvec4(1.0)};
        forEachTexture(*t.material, [&](TextureRole role, const TextureSlot& slot) {
            const std::size_t k = std::size_t(role);
            texel[k] = oracleTexel(t, slot, *t.levels[k], x, y, ambiguous);
        });
        const glm::dvec4 &baseTexel = texel[std::size_t(TextureRole::BaseColor)],
                         &glow = texel[std::size_t(TextureRole::Emissive)],
                         &mr = texel[std::size_t(TextureRole::MetallicRoughness)];
        Material plain = *t.material;
        std::visit(
            [&]<class M>(M& p) {
                p.baseColorTexture = {};
                p.emissiveTexture = {};
                p.alphaMode = AlphaMode::Blend;
                p.alphaCutoff = 0.0f;
                p.color = glm::vec3(glm::dvec3(p.color) * glm::dvec3(baseTexel));
                p.emissive = glm::vec3(glm::dvec3(p.emissive) * glm::dvec3(glow));
                if constexpr (std::is_same_v<M, PbrMaterial>) {
                    p.metallicRoughnessTexture = {};
                    p.roughness = float(double(p.roughness) * mr.g);
                    p.metallic = float(double(p.metallic) * mr.b);
                }
            },
            plain);
        f = shade(plain, in, *input.lights, eye);
        double a = double(mb.alpha.evaluate(in)) * baseTexel.a;
        // The alpha test and the opacity threshold are discontinuities: near them the float
        // pipeline and this double one may decide apart.
        ambiguous |= (mb.alphaCutoff > 0.0f && std::abs(a - double(mb.alphaCutoff)) < 1e-5) ||
                     (a != 1.0 && std::abs(a - 1.0) < 1e-5);
        if (mb.alphaMode == AlphaMode::Mask) a = a >= mb.alphaCutoff ? 1.0 : 0.0;
        if (mb.alphaMode == AlphaMode::Opaque) a = 1.0;
        f.alpha = float(a);
        f.discarded = mb.alphaMode != AlphaMode::Opaque && a < mb.alphaCutoff;
    }
    if (f.discarded) return false;
    s.draw = t.draw;
    s.primitive = t.primitive;
    s.fan = t.fan;
    s.depth = depth;
    // A metallic-roughness texture's error goes through the lighting, which the families keep
    // exact: they sample it nearest, so that it reads the texel the pipeline reads (or the
    // pixel is ambiguous).
    forEachTexture(*t.material, [&](TextureRole role, const TextureSlot&) {
        s.textures += role != TextureRole::MetallicRoughness;
    });
    s.opaque = allOpaque || f.alpha >= 1.0f;
    const double a = s.opaque ? 1.0 : std::clamp(double(f.alpha), 0.0, 1.0);
    s.premultiplied = glm::dvec4(glm::dvec3(f.color) * a, a);
    s.brightest = std::max(
        {std::abs(double(f.color.r)), std::abs(double(f.color.g)), std::abs(double(f.color.b))});
    return true;
}

// A boundary edge's end points.
struct OracleEdge {
    std::int64_t ax, ay, bx, by;
};

// Whether the square of +-1 sub-pixel around (cx, cy) meets segment (a, b): separating axes x,
// y and the segment's normal.
bool squareMeetsSegment(std::int64_t cx, std::int64_t cy, const OracleEdge& e) {
    if (std::max(e.ax, e.bx) < cx - 1 || std::min(e.ax, e.bx) > cx + 1) return false;
    if (std::max(e.ay, e.by) < cy - 1 || std::min(e.ay, e.by) > cy + 1) return false;
    bool below = false, above = false;
    for (const std::int64_t dx : {-1, 1})
        for (const std::int64_t dy : {-1, 1}) {
            const std::int64_t side =
                cross(e.bx - e.ax, e.by - e.ay, cx + dx - e.ax, cy + dy - e.ay);
            below |= side <= 0;
            above |= side >= 0;
        }
    return below && above;
}

std::vector<std::uint8_t> ambiguousMask(const std::vector<FanTriangle>& triangles, int width,
                                        int height) {
    // Edges by draw and end points; the value counts the triangles running it each way.
    std::map<std::tuple<std::uint32_t, std::int64_t, std::int64_t, std::int64_t, std::int64_t>,
             std::array<int, 2>>
        edges;
    for (const FanTriangle& t : triangles)
        for (int k = 0; k < 3; ++k) {
            const Snapped &a = t.v[std::size_t(k)], &b = t.v[std::size_t((k + 1) % 3)];
            const bool forward = std::tie(a.x, a.y) < std::tie(b.x, b.y);
            const Snapped &p = forward ? a : b, &q = forward ? b : a;
            ++edges[{t.draw, p.x, p.y, q.x, q.y}][forward ? 1 : 0];
        }
    std::vector<std::uint8_t> mask(std::size_t(width) * std::size_t(height), 0);
    for (const auto& [key, count] : edges) {
        if (count[0] == 1 && count[1] == 1) continue;  // shared by exactly two, opposite ways
        const OracleEdge e{std::get<1>(key), std::get<2>(key), std::get<3>(key), std::get<4>(key)};
        const PixelRange r =
            centresIn(std::min(e.ax, e.bx) - 1, std::max(e.ax, e.bx) + 1, std::min(e.ay, e.by) - 1,
                      std::max(e.ay, e.by) + 1, width, height);
        for (std::int64_t y = r.y0; y <= r.y1; ++y)
            for (std::int64_t x = r.x0; x <= r.x1; ++x) {
                const std::int64_t cx = x * limits::kSubPixelScale + limits::kHalfPixel;
                const std::int64_t cy = y * limits::kSubPixelScale + limits::kHalfPixel;
                if (squareMeetsSegment(cx, cy, e))
                    mask[std::size_t(y) * std::size_t(width) + std::size_t(x)] = 1;
            }
    }
    return mask;
}

}  // namespace

glm::dvec4 compositeFrontToBack(const std::vector<const OracleSurface*>& surfaces,
                                const glm::dvec4& background) {
    glm::dvec4 color(0.0);
    double transmittance = 1.0;
    for (const OracleSurface* s : surfaces) {
        color += transmittance * s->premultiplied;
        transmittance *= s->opaque ? 0.0 : 1.0 - s->premultiplied.a;
        if (s->opaque) break;
    }
    return color + transmittance * background;
}

OracleResult renderOracle(const FrameInput& input, const glm::vec4& background, bool allOpaque) {
    const int width = input.view.width, height = input.view.height;
    OracleResult r;
    r.width = width;
    r.height = height;
    r.surfaces.resize(std::size_t(width) * std::size_t(height));
    r.textureAmbiguous.assign(r.surfaces.size(), 0);
    LevelCache levels;
    const std::vector<FanTriangle> triangles = setUp(input, levels);
    const glm::vec3 eye(glm::inverse(glm::dmat4(input.view.viewFromWorld))[3]);
    for (const FanTriangle& t : triangles) {
        const PixelRange range = centresOf(t, width, height);
        for (std::int64_t y = range.y0; y <= range.y1; ++y)
            for (std::int64_t x = range.x0; x <= range.x1; ++x) {
                const std::int64_t px = x * limits::kSubPixelScale + limits::kHalfPixel;
                const std::int64_t py = y * limits::kSubPixelScale + limits::kHalfPixel;
                bool inside = true;
                std::array<std::int64_t, 3> e{};
                for (std::size_t k = 0; k < 3; ++k) {
                    const Snapped &a = t.v[(k + 1) % 3], &b = t.v[(k + 2) % 3];
                    inside &= insideNudged(a, b, px, py);
                    e[k] = edgeAt(a, b, px, py);
                }
                OracleSurface s;
                bool ambiguous = false;
                const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
                if (inside && shadeAt(t, int(x), int(y), e, input, eye, allOpaque, s, ambiguous))
                    r.surfaces[i].push_back(s);
                if (ambiguous) r.textureAmbiguous[i] = 1;
            }
    }
    const std::size_t pixels = r.surfaces.size();
    r.color.resize(pixels);
    r.transparentCount.assign(pixels, 0);
    r.opaqueDepth.assign(pixels, 1.0);
    r.magnitude.assign(pixels, 0.0);
    r.brightest.assign(pixels, 0.0);
    const glm::dvec4 bg(background);
    for (std::size_t i = 0; i < pixels; ++i) {
        std::vector<OracleSurface>& list = r.surfaces[i];
        std::sort(list.begin(), list.end(), [](const OracleSurface& a, const OracleSurface& b) {
            return std::tie(a.depth, a.draw, a.primitive, a.fan) <
                   std::tie(b.depth, b.draw, b.primitive, b.fan);
        });
        std::vector<const OracleSurface*> order;
        for (const OracleSurface& s : list) order.push_back(&s);
        r.color[i] = compositeFrontToBack(order, bg);
        glm::dvec4 sums = glm::abs(bg);
        double transmittance = 1.0;
        r.brightest[i] = std::max({std::abs(bg.r), std::abs(bg.g), std::abs(bg.b)});
        for (const OracleSurface& s : list) {
            sums += glm::abs(transmittance * s.premultiplied);
            r.brightest[i] = std::max(r.brightest[i], s.brightest);
            if (s.opaque) {
                r.opaqueDepth[i] = s.depth;
                break;
            }
            transmittance *= 1.0 - s.premultiplied.a;
            ++r.transparentCount[i];
        }
        r.magnitude[i] = std::max({sums.r, sums.g, sums.b, sums.a});
    }
    r.edgeAmbiguous = ambiguousMask(triangles, width, height);
    return r;
}

}  // namespace oitref::test
