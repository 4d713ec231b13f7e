// The construction of conservative covers (cover.h): up to six candidate triangles around a
// set-up triangle, around its part inside the viewport, or around that part's bounding box, each
// rounded to the sub-pixel grid and kept only if an exact check shows the margin and the range;
// the smallest one wins.
#include "cover.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace oitref {

namespace {

using Point = glm::dvec2;  // sub-pixels

// Covers are built with their edges moved out by this much; rounding the vertices to the grid
// (half a sub-pixel per coordinate) must leave cover::kMargin, which the check verifies.
constexpr double kBuildMargin = cover::kMargin + 2.0;
// Distances are checked in double. For vertices on the grid every term is exact but the
// division by the edge length; a clipped region's vertices carry about 2^-27 sub-pixels of
// rounding, and the cross product of 2^25-sized values about 0.03 sub-pixels over an edge
// longer than the margin. The check demands this much more than the margin.
constexpr double kCheckSlack = 0.125;
// An inflation that scales the triangle by more than this loses to the strip cover anyway.
constexpr double kMaxInflation = 64.0;
// A set-up triangle whose vertices lie this far (sub-pixels) or less outside the viewport is
// covered whole; beyond, its part inside the viewport is (the whole one may not fit the range).
constexpr double kNearViewport = double(std::int64_t{1} << 21);

double cross(const Point& a, const Point& b) {
    return a.x * b.y - a.y * b.x;
}

// A convex polygon that contains every pixel centre the triangle can own: the triangle (3
// vertices), its part inside a rectangle (at most 3 + 4), or a rectangle.
struct Region {
    std::array<Point, 8> v{};
    int count = 0;

    void add(const Point& p) {
        assert(count < int(v.size()));
        v[std::size_t(count++)] = p;
    }
    // The bounding box: x0, y0, x1, y1.
    std::array<double, 4> bounds() const {
        std::array<double, 4> b{v[0].x, v[0].y, v[0].x, v[0].y};
        for (int i = 1; i < count; ++i) {
            const Point& p = v[std::size_t(i)];
            b = {std::min(b[0], p.x), std::min(b[1], p.y), std::max(b[2], p.x),
                 std::max(b[3], p.y)};
        }
        return b;
    }
};

struct Candidate {
    std::array<std::int64_t, 3> x{}, y{};
    CoverTriangle::Kind kind = CoverTriangle::Kind::Box;
};

Candidate rounded(const std::array<Point, 3>& p, CoverTriangle::Kind kind) {
    Candidate c;
    for (int i = 0; i < 3; ++i) {
        c.x[std::size_t(i)] = std::llround(p[std::size_t(i)].x);
        c.y[std::size_t(i)] = std::llround(p[std::size_t(i)].y);
    }
    c.kind = kind;
    return c;
}

// The triangle scaled about its incentre so that each edge moves out by the build margin.
std::optional<Candidate> inflated(const Region& t) {
    const Point &a = t.v[0], &b = t.v[1], &c = t.v[2];
    const double la = glm::length(b - c), lb = glm::length(c - a), lc = glm::length(a - b);
    const double perimeter = la + lb + lc;
    const double inradius = std::abs(cross(b - a, c - a)) / perimeter;
    const double scale = (inradius + kBuildMargin) / inradius;
    if (!(scale <= kMaxInflation)) return std::nullopt;
    const Point centre = (la * a + lb * b + lc * c) / perimeter;
    return rounded({centre + scale * (a - centre), centre + scale * (b - centre),
                    centre + scale * (c - centre)},
                   CoverTriangle::Kind::Inflated);
}

// Along the region's longest edge: the bounding rectangle in that edge's frame, grown by the
// build margin, and the triangle of twice its width and height that has the rectangle
// inscribed (its base on the rectangle's base, its sides through the top corners). Tight for
// slivers, where the inflated cover blows up. Nothing for a region that is a point.
std::optional<Candidate> strip(const Region& r) {
    int longest = 0;
    double best = -1;
    for (int i = 0; i < r.count; ++i) {
        const double l = glm::length(r.v[std::size_t((i + 1) % r.count)] - r.v[std::size_t(i)]);
        if (l > best) best = l, longest = i;
    }
    if (!(best > 0)) return std::nullopt;
    const Point p = r.v[std::size_t(longest)];
    const Point u = (r.v[std::size_t((longest + 1) % r.count)] - p) / best;
    Point centroid(0.0);
    for (int i = 0; i < r.count; ++i) centroid += r.v[std::size_t(i)] / double(r.count);
    Point n(-u.y, u.x);
    if (glm::dot(n, centroid - p) < 0) n = -n;
    double s0 = 0, s1 = 0, h0 = 0, h1 = 0;
    for (int i = 0; i < r.count; ++i) {
        const double s = glm::dot(r.v[std::size_t(i)] - p, u),
                     h = glm::dot(r.v[std::size_t(i)] - p, n);
        s0 = std::min(s0, s), s1 = std::max(s1, s), h0 = std::min(h0, h), h1 = std::max(h1, h);
    }
    const double a = s0 - kBuildMargin, b = s1 + kBuildMargin;
    const double c = h0 - kBuildMargin, d = h1 + kBuildMargin;
    const double width = b - a, height = d - c;
    const auto at = [&](double s, double h) { return p + s * u + h * n; };
    return rounded({at(a - width / 2, c), at(b + width / 2, c), at((a + b) / 2, c + 2 * height)},
                   CoverTriangle::Kind::Strip);
}

// The right triangle with legs twice the sides of the grown bounding box [x0, x1] x [y0, y1]:
// its hypotenuse passes through the box's far corner. Integer by construction.
Candidate box(double x0, double y0, double x1, double y1) {
    const auto m = std::int64_t(kBuildMargin);
    const std::int64_t left = std::int64_t(std::floor(x0)) - m,
                       top = std::int64_t(std::floor(y0)) - m;
    const std::int64_t w = std::int64_t(std::ceil(x1)) + m - left,
                       h = std::int64_t(std::ceil(y1)) + m - top;
    return {{left, left + 2 * w, left}, {top, top, top + 2 * h}, CoverTriangle::Kind::Box};
}

Candidate box(const Region& r) {
    const std::array<double, 4> b = r.bounds();
    return box(b[0], b[1], b[2], b[3]);
}

// The area of `c` when it lies in the range and every vertex of `r` is at least the margin
// inside each of its edges; nothing otherwise.
std::optional<double> verifiedArea(const Candidate& c, const Region& r, std::int64_t cx,
                                   std::int64_t cy) {
    for (int i = 0; i < 3; ++i)
        if (std::abs(c.x[std::size_t(i)] - cx) > cover::kRange ||
            std::abs(c.y[std::size_t(i)] - cy) > cover::kRange)
            return std::nullopt;
    const std::int64_t area2 =
        (c.x[1] - c.x[0]) * (c.y[2] - c.y[0]) - (c.y[1] - c.y[0]) * (c.x[2] - c.x[0]);
    if (area2 == 0) return std::nullopt;
    const double orientation = area2 > 0 ? 1.0 : -1.0;  // > 0: the interior is left of each edge
    for (int i = 0; i < 3; ++i) {
        const std::size_t a = std::size_t(i), b = std::size_t((i + 1) % 3);
        const Point from(double(c.x[a]), double(c.y[a]));
        const Point edge(double(c.x[b] - c.x[a]), double(c.y[b] - c.y[a]));
        const double length = glm::length(edge);
        for (int k = 0; k < r.count; ++k) {
            const double d = orientation * cross(edge, r.v[std::size_t(k)] - from) / length;
            if (!(d >= cover::kMargin + kCheckSlack)) return std::nullopt;
        }
    }
    return 0.5 * std::abs(double(area2));
}

// Sutherland-Hodgman against x >= 0, x <= xMax, y >= 0, y <= yMax.
Region clipToRect(const Region& in, double xMax, double yMax) {
    Region r = in;
    for (int side = 0; side < 4 && r.count > 0; ++side) {
        const auto dist = [&](const Point& p) {
            switch (side) {
            case 0: return p.x;
            case 1: return xMax - p.x;
            case 2: return p.y;
            default: return yMax - p.y;
            }
        };
        Region next;
        for (int i = 0; i < r.count; ++i) {
            const Point &p = r.v[std::size_t(i)], &q = r.v[std::size_t((i + 1) % r.count)];
            const double dp = dist(p), dq = dist(q);
            if (dp >= 0) next.v[std::size_t(next.count++)] = p;
            if ((dp >= 0) != (dq >= 0))
                next.v[std::size_t(next.count++)] = p + (dp / (dp - dq)) * (q - p);
        }
        r = next.count >= 3 ? next : Region{};
    }
    return r;
}

}  // namespace

CoverTriangle coverTriangle(const SetupTriangle& t, int width, int height) {
    const double xMax = double(width * limits::kSubPixelScale),
                 yMax = double(height * limits::kSubPixelScale);
    const std::int64_t cx = std::int64_t{width} * limits::kHalfPixel,
                       cy = std::int64_t{height} * limits::kHalfPixel;
    Region whole;
    whole.count = 3;
    bool inside = true, near = true;
    for (std::size_t i = 0; i < 3; ++i) {
        whole.v[i] = Point(double(t.x[i]), double(t.y[i]));
        inside &=
            whole.v[i].x >= 0 && whole.v[i].x <= xMax && whole.v[i].y >= 0 && whole.v[i].y <= yMax;
        near &= whole.v[i].x >= -kNearViewport && whole.v[i].x <= xMax + kNearViewport &&
                whole.v[i].y >= -kNearViewport && whole.v[i].y <= yMax + kNearViewport;
    }

    Candidate best;
    double bestArea = 0;
    bool found = false;
    const auto consider = [&](const std::optional<Candidate>& c, const Region& r) {
        if (!c) return;
        const std::optional<double> area = verifiedArea(*c, r, cx, cy);
        if (area && (!found || *area < bestArea)) best = *c, bestArea = *area, found = true;
    };
    if (near) {
        consider(inflated(whole), whole);
        // The strip and the box cover at least four times the triangle's area (twice a
        // rectangle that holds the triangle, which is at least twice the triangle): an
        // inflated cover within that beats them.
        const double area = 0.5 * double(t.area2);
        if (!found || bestArea > 4.0 * area) {
            consider(strip(whole), whole);
            consider(box(whole), whole);
        }
    }
    if (!inside) {
        // Every pixel centre lies in [0, xMax] x [0, yMax]: cover the triangle's part there,
        // and the part of its bounding box there (a rectangle; always fits the range).
        const Region clipped = clipToRect(whole, xMax, yMax);
        if (clipped.count >= 3) {
            consider(strip(clipped), clipped);
            consider(box(clipped), clipped);
        }
        // Set-up triangles hold a pixel centre of the viewport in their bounding box, so this
        // rectangle is never empty.
        const std::array<double, 4> b = whole.bounds();
        const double x0 = std::max(0.0, b[0]), y0 = std::max(0.0, b[1]);
        const double x1 = std::min(xMax, b[2]), y1 = std::min(yMax, b[3]);
        Region rect;
        for (const Point& p : {Point(x0, y0), Point(x1, y0), Point(x1, y1), Point(x0, y1)})
            rect.add(p);
        consider(box(x0, y0, x1, y1), rect);
    }
    if (!found) throw std::logic_error("no conservative cover verified for a set-up triangle");
    CoverTriangle out;
    for (std::size_t i = 0; i < 3; ++i) {
        out.x[i] = std::int32_t(best.x[i]);
        out.y[i] = std::int32_t(best.y[i]);
    }
    out.kind = best.kind;
    return out;
}

}  // namespace oitref
