// Building the light grid: frustum culling of local lights, depth slices, and binning each light
// by its rasterized proxy or its analytic sphere bounds (light_grid_builder.h).
#include "light_grid_builder.h"

#include "projection.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

namespace oitref {

namespace {

// Spheres are binned slightly larger than they are, so that float rounding in the fragments'
// positions and in the light's window (lights.h) cannot put a lit fragment outside its cell's
// bounds: relative and absolute margins on the radius, and an absolute one in cells.
constexpr double kRadiusMargin = 1e-4;
constexpr double kCellMargin = 1e-3;

using DVec2 = glm::dvec2;
using DVec4 = glm::dvec4;

// A proxy for the unit sphere (Fig. 7a's light volume): an icosahedron subdivided once (80
// faces), its vertices pushed out so that every face plane lies at least 1 from the centre,
// which puts the whole sphere inside it.
struct Proxy {
    std::vector<glm::dvec3> vertices;
    std::vector<std::array<int, 3>> faces;
};

const Proxy& unitSphereProxy() {
    static const Proxy proxy = [] {
        Proxy p;
        const double g = (1.0 + std::sqrt(5.0)) / 2.0;
        p.vertices = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                      {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
        for (glm::dvec3& v : p.vertices) v = glm::normalize(v);
        const std::vector<std::array<int, 3>> ico = {
            {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
            {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
        const auto midpoint = [&p](int a, int b) {
            p.vertices.push_back(
                glm::normalize(p.vertices[std::size_t(a)] + p.vertices[std::size_t(b)]));
            return int(p.vertices.size()) - 1;
        };
        for (const auto& [a, b, c] : ico) {
            const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
            p.faces.push_back({a, ab, ca});
            p.faces.push_back({b, bc, ab});
            p.faces.push_back({c, ca, bc});
            p.faces.push_back({ab, bc, ca});
        }
        double inradius = 1.0;
        for (const auto& f : p.faces) {
            const glm::dvec3 &a = p.vertices[std::size_t(f[0])], &b = p.vertices[std::size_t(f[1])],
                             &c = p.vertices[std::size_t(f[2])];
            const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
            inradius = std::min(inradius, std::abs(glm::dot(n, a)));
        }
        for (glm::dvec3& v : p.vertices) v /= inradius;
        return p;
    }();
    return proxy;
}

// Sutherland-Hodgman against the half-space dot(plane, v) >= offset of homogeneous points.
std::vector<DVec4> clipPolygon(const std::vector<DVec4>& in, const DVec4& plane,
                               double offset = 0.0) {
    std::vector<DVec4> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const DVec4 &a = in[i], &b = in[(i + 1) % in.size()];
        const double da = glm::dot(plane, a) - offset, db = glm::dot(plane, b) - offset;
        if (da >= 0.0) out.push_back(a);
        if ((da >= 0.0) != (db >= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

// True when the 3x3 part of m has orthonormal columns (a rigid view): lengths are kept.
bool isRigid(const glm::dmat4& m) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double d = glm::dot(glm::dvec3(m[i]), glm::dvec3(m[j]));
            if (std::abs(d - (i == j ? 1.0 : 0.0)) > 1e-5) return false;
        }
    return true;
}

// An upper bound of how much m's 3x3 part lengthens a vector (its Frobenius norm, or 1).
double lengthScale(const glm::dmat4& m) {
    if (isRigid(m)) return 1.0;
    double s = 0.0;
    for (int i = 0; i < 3; ++i) s += glm::dot(glm::dvec3(m[i]), glm::dvec3(m[i]));
    return std::sqrt(s);
}

// The range of u = a / -z over the disk of centre (a, z) = c and radius r cut by z <= nearZ
// (in front of the near plane; nearZ < 0), in the plane of one screen axis and the view axis.
// Its extremes lie where a line through the eye supports the cut disk: at a point where the
// line is tangent to the circle, if that point is in front of the near plane, or at an end of
// the chord the near plane cuts (Mara and McGuire 2013). False when nothing is in front.
bool projectedRange(DVec2 c, double r, double nearZ, double& lo, double& hi) {
    lo = INFINITY;
    hi = -INFINITY;
    const auto take = [&](double a, double z) {
        const double u = a / -z;
        lo = std::min(lo, u);
        hi = std::max(hi, u);
    };
    const double d2 = glm::dot(c, c);
    if (d2 > r * r) {
        const double d = std::sqrt(d2), t = std::sqrt(d2 - r * r);
        const DVec2 along = c / d, across(-along.y, along.x);
        const double cosT = t / d, sinT = r / d;
        for (const double side : {-1.0, 1.0}) {
            const DVec2 p = t * (cosT * along + side * sinT * across);
            if (p.y <= nearZ) take(p.x, p.y);
        }
    }
    const double h = nearZ - c.y;
    if (std::abs(h) < r) {
        const double k = std::sqrt(r * r - h * h);
        take(c.x - k, nearZ);
        take(c.x + k, nearZ);
    }
    return lo <= hi;
}

}  // namespace

// The builder of one grid for one view: the camera state the binning needs, and the grid it
// fills (a friend of LightGrid).
class LightGridBuilder {
public:
    LightGridBuilder(LightGrid& grid, const View& view)
        : g_(grid), width_(view.width), height_(view.height),
          viewFromWorld_(glm::dmat4(view.viewFromWorld)),
          clipFromView_(glm::dmat4(view.clipFromView)), viewScale_(lengthScale(viewFromWorld_)) {}

    void build(const LightSet& lights, const LightGridSettings& settings,
               const ParallelFor& parallelFor);

private:
    struct Sphere {
        glm::dvec3 centre;
        double radius;  // 0: unbounded
    };
    // A light being binned, and the depth slices its sphere meets.
    struct Target {
        std::uint32_t light;
        int firstSlice, lastSlice;
    };
    void binRaster(const Target& t, const Sphere& s);
    bool binAnalytic(const Target& t, const Sphere& s);
    void rasterizeConservative(const Target& t, const std::vector<glm::dvec2>& polygon);
    glm::dvec2 toCells(const glm::dvec4& clip) const;
    void setRect(const Target& t, int x0, int y0, int x1, int y1);
    void setBit(const Target& t, int cx, int cy);
    void setSlices(int requested);
    double windowDepth(double distance) const;  // of a point at this view distance
    Target target(std::uint32_t light, const Sphere& s) const;

    LightGrid& g_;
    int width_, height_;
    glm::dmat4 viewFromWorld_, clipFromView_;
    double viewScale_;  // how much viewFromWorld lengthens a radius (lengthScale)
};

void buildLightGrid(LightGrid& grid, const LightSet& lights, const View& view,
                    const LightGridSettings& settings, const ParallelFor& parallelFor) {
    LightGridBuilder(grid, view).build(lights, settings, parallelFor);
}

void LightGridBuilder::build(const LightSet& lights, const LightGridSettings& settings,
                             const ParallelFor& parallelFor) {
    if (settings.cellSize < 1 || settings.cellSize > 1024)
        throw std::invalid_argument("the light grid's cells are 1 to 1024 pixels wide, not " +
                                    std::to_string(settings.cellSize));
    if (settings.depthSlices < 0 || settings.depthSlices > 64)
        throw std::invalid_argument("the light grid takes 0 to 64 depth slices, not " +
                                    std::to_string(settings.depthSlices));
    g_.lights_ = &lights;
    g_.cellSize_ = settings.cellSize;
    g_.cellsX_ = (width_ + g_.cellSize_ - 1) / g_.cellSize_;
    g_.cellsY_ = (height_ + g_.cellSize_ - 1) / g_.cellSize_;
    setSlices(settings.depthSlices);

    // Number the local lights that can reach the view: a sphere wholly outside a plane of the
    // frustum (Gribb and Hartmann's planes of clipFromWorld) lights no fragment.
    const glm::dmat4 rows = glm::transpose(clipFromView_ * viewFromWorld_);
    const std::array<DVec4, 6> planes = {rows[3] + rows[0], rows[3] - rows[0], rows[3] + rows[1],
                                         rows[3] - rows[1], rows[3] + rows[2], rows[3] - rows[2]};
    std::vector<Sphere> spheres;
    g_.local_.clear();
    std::uint32_t index = 0;
    const auto consider = [&](const glm::vec3& position, float range) {
        // The absolute part covers the rounding of light.position - p (lights.h), which
        // grows with the coordinates' magnitude.
        const double magnitude = glm::length(glm::dvec3(position)) + 1.0;
        const Sphere s{glm::dvec3(position),
                       range > 0.0f ? double(range) * (1.0 + kRadiusMargin) + 1e-5 * magnitude
                                    : 0.0};
        bool visible = true;
        if (range > 0.0f)
            for (const DVec4& p : planes) {
                const double len = glm::length(glm::dvec3(p));
                visible &= !(len > 0.0 && glm::dot(p, DVec4(s.centre, 1.0)) < -s.radius * len);
            }
        if (visible) {
            g_.local_.push_back(index);
            spheres.push_back(s);
        }
        ++index;
    };
    for (const PointLight& l : lights.points) consider(l.position, l.range);
    for (const SpotLight& l : lights.spots) consider(l.position, l.range);
    g_.layers_ = int((g_.local_.size() + 31) / 32);
    g_.words_.assign(std::size_t(g_.cellsX_) * std::size_t(g_.cellsY_) * std::size_t(g_.slices_) *
                         std::size_t(g_.layers_),
                     0u);

    const auto bin = [&](std::size_t light) {
        const Sphere& s = spheres[light];
        const Target t = target(std::uint32_t(light), s);
        if (s.radius == 0.0 || settings.culling == LightCulling::None)
            setRect(t, 0, 0, g_.cellsX_ - 1, g_.cellsY_ - 1);
        else if (settings.culling == LightCulling::Analytic && binAnalytic(t, s))
            return;
        else
            binRaster(t, s);
    };
    if (parallelFor)
        parallelFor(spheres.size(), bin);
    else
        for (std::size_t l = 0; l < spheres.size(); ++l) bin(l);
}

// Slices of view distance d from near n to far f, geometric under a perspective projection
// (d_k = n (f / n)^(k / S), as clustered shading cuts them) and even under an orthographic one,
// kept as the window depth where each starts. Other projections get one slice.
void LightGridBuilder::setSlices(int requested) {
    g_.slices_ = 1;
    g_.sliceStarts_.assign(1, 0.0f);
    if (requested <= 1) return;
    const ProjectionDepth projection = projectionDepth(clipFromView_);
    const bool perspective = projection.kind == ProjectionDepth::Kind::Perspective;
    if (projection.kind == ProjectionDepth::Kind::Other) return;
    const double n = projection.nearDistance, f = projection.farDistance;
    if (!(n > 0.0 && f > n)) return;
    std::vector<float> starts;
    for (int k = 0; k < requested; ++k) {
        const double t = double(k) / requested;
        const double d = perspective ? n * std::pow(f / n, t) : n + (f - n) * t;
        starts.push_back(k == 0 ? 0.0f : float(windowDepth(d)));
        if (k > 0 && !(starts[std::size_t(k)] > starts[std::size_t(k) - 1])) return;
    }
    g_.slices_ = requested;
    g_.sliceStarts_ = std::move(starts);
}

double LightGridBuilder::windowDepth(double distance) const {
    const glm::dmat4& P = clipFromView_;
    const double z = -distance;
    return 0.5 * (P[2][2] * z + P[3][2]) / (P[2][3] * z + P[3][3]) + 0.5;
}

// The light and the slices its sphere's view-depth range meets, widened by a margin far
// above the rounding of a fragment's window depth.
LightGridBuilder::Target LightGridBuilder::target(std::uint32_t light, const Sphere& s) const {
    if (g_.slices_ == 1 || s.radius == 0.0) return {light, 0, g_.slices_ - 1};
    constexpr double kDepthMargin = 1e-5;
    const double d = -(viewFromWorld_ * DVec4(s.centre, 1.0)).z;
    const double r = s.radius * viewScale_;
    const double lo = windowDepth(std::max(d - r, 1e-30)) - kDepthMargin;
    const double hi = windowDepth(std::max(d + r, 1e-30)) + kDepthMargin;
    return {light, g_.sliceOf(float(std::max(lo, 0.0))), g_.sliceOf(float(std::min(hi, 1.0)))};
}

void LightGridBuilder::setBit(const Target& t, int cx, int cy) {
    const std::size_t cell = std::size_t(cy) * std::size_t(g_.cellsX_) + std::size_t(cx);
    for (int slice = t.firstSlice; slice <= t.lastSlice; ++slice) {
        std::uint32_t& word = g_.words_[(cell * std::size_t(g_.slices_) + std::size_t(slice)) *
                                            std::size_t(g_.layers_) +
                                        t.light / 32];
        std::atomic_ref(word).fetch_or(1u << (t.light % 32), std::memory_order_relaxed);
    }
}

void LightGridBuilder::setRect(const Target& t, int x0, int y0, int x1, int y1) {
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, g_.cellsX_ - 1);
    y1 = std::min(y1, g_.cellsY_ - 1);
    for (int cy = y0; cy <= y1; ++cy)
        for (int cx = x0; cx <= x1; ++cx) setBit(t, cx, cy);
}

DVec2 LightGridBuilder::toCells(const DVec4& clip) const {
    const double iw = 1.0 / clip.w;
    return {(clip.x * iw * 0.5 + 0.5) * width_ / g_.cellSize_,
            (0.5 - clip.y * iw * 0.5) * height_ / g_.cellSize_};
}

void LightGridBuilder::binRaster(const Target& t, const Sphere& s) {
    const Proxy& proxy = unitSphereProxy();
    const glm::dmat4 clipFromWorld = clipFromView_ * viewFromWorld_;
    std::vector<DVec4> clip;
    clip.reserve(proxy.vertices.size());
    for (const glm::dvec3& v : proxy.vertices)
        clip.push_back(clipFromWorld * DVec4(s.centre + s.radius * v, 1.0));
    // The near plane (z >= -w), and w clearly above 0 for matrices whose near plane does not
    // imply it (a tiny fraction of the face's largest w, far above the clip's rounding).
    const DVec4 nearPlane(0.0, 0.0, 1.0, 1.0), positiveW(0.0, 0.0, 0.0, 1.0);
    for (const auto& f : proxy.faces) {
        std::vector<DVec4> polygon = {clip[std::size_t(f[0])], clip[std::size_t(f[1])],
                                      clip[std::size_t(f[2])]};
        double wScale = 0.0;
        for (const DVec4& v : polygon) wScale = std::max(wScale, std::abs(v.w));
        polygon = clipPolygon(clipPolygon(polygon, nearPlane), positiveW, 1e-9 * wScale);
        if (polygon.size() < 3) continue;
        std::vector<DVec2> cells;
        for (const DVec4& v : polygon)
            if (v.w > 0.0) cells.push_back(toCells(v));
        if (cells.size() == polygon.size())
            rasterizeConservative(t, cells);
        else
            setRect(t, 0, 0, g_.cellsX_ - 1, g_.cellsY_ - 1);  // cannot happen; stay conservative
    }
}

// Every cell the convex polygon overlaps at all (Fig. 8b): the cells of its bounding box that
// no edge separates from it (the separating axis test of a box and a convex polygon).
void LightGridBuilder::rasterizeConservative(const Target& t, const std::vector<DVec2>& p) {
    DVec2 lo(INFINITY), hi(-INFINITY);
    double area = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        lo = glm::min(lo, p[i]);
        hi = glm::max(hi, p[i]);
        const DVec2& q = p[(i + 1) % p.size()];
        area += p[i].x * q.y - q.x * p[i].y;
    }
    // Clamped before the cast: a face near w = 0 projects far outside the grid.
    const auto cell = [](double v, int cells) {
        return int(std::clamp(std::floor(v), -1.0, double(cells)));
    };
    const int x0 = cell(lo.x - kCellMargin, g_.cellsX_), y0 = cell(lo.y - kCellMargin, g_.cellsY_);
    const int x1 = cell(hi.x + kCellMargin, g_.cellsX_), y1 = cell(hi.y + kCellMargin, g_.cellsY_);
    if (x0 > x1 || y0 > y1) return;
    // A polygon seen edge-on has no inside to test against: its bounding box covers it.
    if (std::abs(area) < 1e-12) {
        setRect(t, x0, y0, x1, y1);
        return;
    }
    const double side = area > 0.0 ? 1.0 : -1.0;
    for (int cy = std::max(y0, 0); cy <= std::min(y1, g_.cellsY_ - 1); ++cy)
        for (int cx = std::max(x0, 0); cx <= std::min(x1, g_.cellsX_ - 1); ++cx) {
            bool separated = false;
            for (std::size_t i = 0; i < p.size() && !separated; ++i) {
                const DVec2 e = p[(i + 1) % p.size()] - p[i];
                const DVec2 out = side * DVec2(e.y, -e.x);  // outward normal of the edge
                // The cell's corner farthest inside: the cell is outside if even it is.
                const DVec2 corner(out.x > 0.0 ? cx : cx + 1, out.y > 0.0 ? cy : cy + 1);
                separated = glm::dot(out, corner - p[i]) > kCellMargin * glm::length(out);
            }
            if (!separated) setBit(t, cx, cy);
        }
}

// Cells of the bounds of the sphere's projection, clipped at the near plane, for projections
// where a screen axis depends on its view axis and depth only: perspective (w = -z) and
// orthographic (w = 1). False for any other matrix (the caller rasterizes the proxy instead).
bool LightGridBuilder::binAnalytic(const Target& t, const Sphere& s) {
    const glm::dmat4& P = clipFromView_;  // P[column][row]
    // x_clip from x and z, y_clip from y and z, z_clip from z (no oblique near plane).
    const bool axesSeparate = P[1][0] == 0.0 && P[0][1] == 0.0 && P[0][3] == 0.0 &&
                              P[1][3] == 0.0 && P[0][2] == 0.0 && P[1][2] == 0.0;
    // w = -z, and the near plane in front of the eye: z_ndc >= -1 where (P22 - 1) z >= -P32,
    // which is z <= nearZ < 0 when P22 < 1 (not with a reversed depth range).
    const bool perspective = axesSeparate && P[3][0] == 0.0 && P[3][1] == 0.0 && P[2][3] == -1.0 &&
                             P[3][3] == 0.0 && P[2][2] < 1.0 && -P[3][2] / (P[2][2] - 1.0) < 0.0;
    const bool orthographic =
        axesSeparate && P[2][3] == 0.0 && P[3][3] == 1.0 && P[2][0] == 0.0 && P[2][1] == 0.0;
    if (!perspective && !orthographic) return false;
    const glm::dvec3 c = glm::dvec3(viewFromWorld_ * DVec4(s.centre, 1.0));
    const double r = s.radius * viewScale_;
    double ndc[2][2];  // [axis][lo, hi]
    if (perspective) {
        const double nearZ = -P[3][2] / (P[2][2] - 1.0);
        for (int a = 0; a < 2; ++a) {
            double lo, hi;
            if (!projectedRange({c[a], c.z}, r, nearZ, lo, hi)) return true;  // all behind
            // ndc = P[a][a] u - P[2][a] with u = coordinate / -z.
            const double e0 = P[a][a] * lo - P[2][a], e1 = P[a][a] * hi - P[2][a];
            ndc[a][0] = std::min(e0, e1);
            ndc[a][1] = std::max(e0, e1);
        }
    } else {
        for (int a = 0; a < 2; ++a) {
            const double e0 = P[a][a] * (c[a] - r) + P[3][a], e1 = P[a][a] * (c[a] + r) + P[3][a];
            ndc[a][0] = std::min(e0, e1);
            ndc[a][1] = std::max(e0, e1);
        }
    }
    const auto cellX = [&](double x) { return (x * 0.5 + 0.5) * width_ / g_.cellSize_; };
    const auto cellY = [&](double y) { return (0.5 - y * 0.5) * height_ / g_.cellSize_; };
    const double x0 = cellX(ndc[0][0]) - kCellMargin, x1 = cellX(ndc[0][1]) + kCellMargin;
    const double y0 = cellY(ndc[1][1]) - kCellMargin, y1 = cellY(ndc[1][0]) + kCellMargin;
    if (x1 < 0.0 || y1 < 0.0 || x0 >= g_.cellsX_ || y0 >= g_.cellsY_) return true;
    setRect(t, int(std::floor(std::max(x0, 0.0))), int(std::floor(std::max(y0, 0.0))),
            int(std::floor(std::min(x1, double(g_.cellsX_)))),
            int(std::floor(std::min(y1, double(g_.cellsY_)))));
    return true;
}

}  // namespace oitref
