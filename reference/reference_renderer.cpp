#include "reference_renderer.h"

#include "embree_scene.h"

#include "raster/binner.h"
#include "raster/depth_order.h"
#include "raster/executor.h"
#include "raster/limits.h"

#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>

namespace oitref {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The world-space triangle the rasterizer actually draws: each snapped window vertex, at its
// window depth and clip w, mapped back through the inverse view-projection. A projective map
// keeps lines straight, so it projects exactly onto the snapped screen triangle
// (shared/notes/coverage-agreement.md).
std::vector<glm::vec3> snappedWorldTriangles(std::span<const SetupTriangle> triangles,
                                             const View& view) {
    const glm::dmat4 worldFromClip = glm::inverse(glm::dmat4(view.clipFromWorld()));
    const double s = double(limits::kSubPixelScale);
    std::vector<glm::vec3> out(triangles.size() * 3);
    for (std::size_t i = 0; i < triangles.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const SetupTriangle& t = triangles[i];
            const double w = 1.0 / double(t.invW[k]);
            const glm::dvec4 ndc(2.0 * (t.x[k] / s) / view.width - 1.0,
                                 1.0 - 2.0 * (t.y[k] / s) / view.height,
                                 2.0 * double(t.windowDepth[k]) - 1.0, 1.0);
            const glm::dvec4 world = worldFromClip * glm::dvec4(glm::dvec3(ndc) * w, w);
            out[3 * i + std::size_t(k)] = glm::vec3(glm::dvec3(world) / world.w);
        }
    return out;
}

// A pixel centre within this many sub-pixels of an edge of a reported triangle may be owned by
// a neighbour that Embree did not report: robust mode is watertight, so the ray meets one of
// the two triangles of an edge, but which one depends on float rounding, not on the fill rule
// (and at vertices it can miss; shared/notes/embree-ground-truth.md §2).
constexpr double kEdgeBand = 1.0;

// The set-up triangles around each vertex. Vertices a mesh shares are bit-identical after setup
// (one clip vertex), so (x, y, depth, 1/w) identifies them; a sorted table keeps lookups
// deterministic.
class VertexAdjacency {
public:
    explicit VertexAdjacency(const std::vector<SetupTriangle>& triangles) {
        entries_.reserve(triangles.size() * 3);
        for (std::uint32_t i = 0; i < triangles.size(); ++i)
            for (int k = 0; k < 3; ++k) entries_.push_back({keyOf(triangles[i], k), i});
        std::sort(entries_.begin(), entries_.end());
    }

    // Appends the triangles around vertex k of t to `out`.
    void around(const SetupTriangle& t, int k, std::vector<std::uint32_t>& out) const {
        const Key key = keyOf(t, k);
        auto it = std::lower_bound(entries_.begin(), entries_.end(), Entry{key, 0});
        for (; it != entries_.end() && it->key == key; ++it) out.push_back(it->triangle);
    }

private:
    using Key = std::array<std::uint32_t, 4>;
    struct Entry {
        Key key;
        std::uint32_t triangle;
        auto operator<=>(const Entry&) const = default;
    };
    static Key keyOf(const SetupTriangle& t, int k) {
        return {std::bit_cast<std::uint32_t>(t.x[k]), std::bit_cast<std::uint32_t>(t.y[k]),
                std::bit_cast<std::uint32_t>(t.windowDepth[k]),
                std::bit_cast<std::uint32_t>(t.invW[k])};
    }
    std::vector<Entry> entries_;
};

// A shaded surface along the ray.
struct HitSurface {
    DepthKey key;
    float t;  // Embree's ray parameter of the hit, negative for a surface completed near an edge
    glm::dvec4 premultiplied;
    bool opaque;
};

// The ray as Embree received it, with its clip-space z and w as linear functions of t (for
// the depth check): clip(t) = clipFromWorld * (origin + t * direction).
struct Ray {
    double z0, zt, w0, wt;
    double windowDepth(double t) const { return 0.5 * (z0 + t * zt) / (w0 + t * wt) + 0.5; }
};

struct PixelTracer {
    const FrameInput& input;
    const std::vector<SetupTriangle>& triangles;
    const VertexAdjacency& adjacency;
    const EmbreeScene& scene;
    const glm::dmat4 worldFromClip;
    const glm::dmat4 clipFromWorld;
    const glm::vec3 eye;
    const glm::vec4 background;
    const ReferenceOptions& options;
    Image& image;
    std::vector<std::uint8_t>& ambiguous;
    std::vector<DebugHit>& debugHits;  // written only for options.debugPixel, by one task

    struct Counters {
        std::uint64_t hits = 0, duplicates = 0, rejected = 0, surfaces = 0, ambiguous = 0;
        std::uint64_t edgeSamples = 0, completed = 0;
        double worstDepth = 0;
    };

    // The ray through the pixel centre, from the near plane (t = 0) to the far plane (1).
    void primaryRay(int x, int y, glm::vec3& origin, glm::vec3& direction) const {
        const double nx = 2.0 * (x + 0.5) / input.view.width - 1.0;
        const double ny = 1.0 - 2.0 * (y + 0.5) / input.view.height;
        const glm::dvec4 n = worldFromClip * glm::dvec4(nx, ny, -1.0, 1.0);
        const glm::dvec4 f = worldFromClip * glm::dvec4(nx, ny, 1.0, 1.0);
        origin = glm::vec3(glm::dvec3(n) / n.w);
        direction = glm::vec3(glm::dvec3(f) / f.w - glm::dvec3(n) / n.w);
    }

    // Everything after traversal for pixel (x, y), whose ray gave `hits`.
    void resolve(int x, int y, const glm::vec3& origin, const glm::vec3& direction,
                 std::vector<EmbreeHit>& hits, std::vector<HitSurface>& surfaces,
                 std::vector<std::uint32_t>& neighbours, std::vector<std::uint64_t>& order,
                 Counters& c) const {
        const glm::dvec4 c0 = clipFromWorld * glm::dvec4(glm::dvec3(origin), 1.0);
        const glm::dvec4 ct = clipFromWorld * glm::dvec4(glm::dvec3(direction), 0.0);
        const Ray ray{c0.z, ct.z, c0.w, ct.w};
        c.hits += hits.size();
        std::sort(hits.begin(), hits.end(), [](const EmbreeHit& a, const EmbreeHit& b) {
            return a.primitive != b.primitive ? a.primitive < b.primitive : a.t < b.t;
        });

        const std::int64_t px = std::int64_t{x} * limits::kSubPixelScale + limits::kHalfPixel;
        const std::int64_t py = std::int64_t{y} * limits::kSubPixelScale + limits::kHalfPixel;
        surfaces.clear();
        neighbours.clear();
        const bool debug = options.debugPixel && *options.debugPixel == glm::ivec2(x, y);
        const auto record = [&](std::uint32_t i, float tHit, DebugHit::Fate fate) {
            if (debug)
                debugHits.push_back(
                    {i, triangles[i].drawIndex, triangles[i].primitiveIndex, tHit, fate});
        };
        for (std::size_t h = 0; h < hits.size(); ++h) {
            if (h > 0 && hits[h].primitive == hits[h - 1].primitive) {
                ++c.duplicates;
                record(hits[h].primitive, hits[h].t, DebugHit::Fate::Duplicate);
                continue;
            }
            const SetupTriangle& t = triangles[hits[h].primitive];
            // Ownership by the rasterizer's own fixed-point test and top-left rule, so that a
            // sample on a shared edge belongs to exactly one of the two triangles.
            std::int64_t e[3];
            const bool covered = ownsSample(t, px, py, e);
            // Near an edge, the triangles around its two vertices may own the sample.
            for (int k = 0; k < 3; ++k)
                if (double(e[k]) * double(e[k]) <=
                    kEdgeBand * kEdgeBand *
                        (double(t.edge[k].a) * t.edge[k].a + double(t.edge[k].b) * t.edge[k].b)) {
                    adjacency.around(t, (k + 1) % 3, neighbours);
                    adjacency.around(t, (k + 2) % 3, neighbours);
                }
            if (!covered) {
                ++c.rejected;
                record(hits[h].primitive, hits[h].t, DebugHit::Fate::NotOwned);
                continue;
            }
            record(hits[h].primitive, hits[h].t, DebugHit::Fate::Owned);
            shade(hits[h].primitive, x, y, e, &hits[h], surfaces);
        }
        if (!neighbours.empty())
            completeNearEdge(x, y, px, py, hits, neighbours, surfaces, c, debug);
        c.surfaces += surfaces.size();
        c.worstDepth = std::max(c.worstDepth, worstDepthDifference(surfaces, ray));
        composite(x, y, surfaces, order);
    }

    // Near an edge, the owner of the sample may be a triangle Embree did not report: test the
    // triangles around that edge's vertices with the same fixed-point rule and add those that
    // own it. A pixel where that found a surface is edge-ambiguous for Embree alone; the
    // answer is still exact.
    void completeNearEdge(int x, int y, std::int64_t px, std::int64_t py,
                          const std::vector<EmbreeHit>& hits,
                          std::vector<std::uint32_t>& neighbours, std::vector<HitSurface>& surfaces,
                          Counters& c, bool debug) const {
        ++c.edgeSamples;
        std::sort(neighbours.begin(), neighbours.end());
        neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
        bool added = false;
        for (const std::uint32_t i : neighbours) {
            const bool reported = std::binary_search(
                hits.begin(), hits.end(), EmbreeHit{i, 0, 0, 0},
                [](const EmbreeHit& a, const EmbreeHit& b) { return a.primitive < b.primitive; });
            if (reported) continue;
            const SetupTriangle& t = triangles[i];
            std::int64_t e[3];
            const bool covered = ownsSample(t, px, py, e);
            if (!covered) continue;
            shade(i, x, y, e, nullptr, surfaces);
            ++c.completed;
            if (debug)
                debugHits.push_back(
                    {i, t.drawIndex, t.primitiveIndex, 0.0f, DebugHit::Fate::Completed});
            added = true;
        }
        if (added) {
            ambiguous[image.index(x, y)] = 1;
            ++c.ambiguous;
        }
    }

    // `hit` is Embree's record of the sample, or nullptr for a surface found by the bins.
    void shade(std::uint32_t index, int x, int y, const std::int64_t e[3], const EmbreeHit* hit,
               std::vector<HitSurface>& surfaces) const {
        const SetupTriangle& t = triangles[index];
        FragmentInput in;
        in.pixel = {x, y};
        // Window depth from the same screen-space plane the rasterizer evaluates, so that both
        // sides sort by identical keys.
        const float invArea = 1.0f / static_cast<float>(t.area2);
        const float l1 = static_cast<float>(e[1]) * invArea,
                    l2 = static_cast<float>(e[2]) * invArea;
        const float z0 = t.windowDepth[0];
        in.windowDepth = z0 + l1 * (t.windowDepth[1] - z0) + l2 * (t.windowDepth[2] - z0);
        if (in.windowDepth < 0.0f || in.windowDepth > 1.0f) return;
        // The same attributes as the rasterizer, bit for bit.
        in.frontFacing = t.frontFacing;
        in.drawIndex = t.drawIndex;
        in.primitiveIndex = t.primitiveIndex;
        in.objectId = t.objectId;
        in.eye = eye;
        const ShadedFragment f = std::visit(
            [&](const auto& m) {
                if (readsAttributes(m)) interpolateAttributes(t, l1, l2, in);
                return oitref::shade(m, in, *input.lights, eye);
            },
            input.materials[t.materialIndex]);
        if (f.discarded) return;
        const bool opaque = options.allOpaque || f.opaque();
        const double a = opaque ? 1.0 : std::clamp(double(f.alpha), 0.0, 1.0);
        surfaces.push_back({{in.windowDepth, t.drawIndex, t.primitiveIndex},
                            hit ? hit->t : -1.0f,
                            glm::dvec4(glm::dvec3(f.color) * a, a),
                            opaque});
    }

    // Embree's distance along the ray, turned into window depth, against the plane's depth:
    // checks that the ray met the snapped triangle where the sample is.
    static double worstDepthDifference(const std::vector<HitSurface>& surfaces, const Ray& ray) {
        double worst = 0;
        for (const HitSurface& s : surfaces)
            if (s.t >= 0.0f)
                worst = std::max(worst, std::abs(ray.windowDepth(s.t) - double(s.key.depth)));
        return worst;
    }

    // Sorts the surfaces by the design's total order, through 64-bit keys (depth bits, index):
    // window depths are in [0, 1], whose float bits order as unsigned integers (+ 0.0f turns
    // -0 into +0), and sorting integers costs a fraction of sorting the surfaces (10 % of the
    // reference's time on planes-64). Runs of equal depth are then ordered by the full key.
    void sortByDepth(const std::vector<HitSurface>& surfaces,
                     std::vector<std::uint64_t>& order) const {
        order.resize(surfaces.size());
        for (std::size_t i = 0; i < surfaces.size(); ++i)
            order[i] =
                std::uint64_t{std::bit_cast<std::uint32_t>(surfaces[i].key.depth + 0.0f)} << 32 | i;
        std::sort(order.begin(), order.end());
        const auto depthBits = [](std::uint64_t k) { return k >> 32; };
        for (auto run = order.begin(); run != order.end();) {
            auto end = run + 1;
            while (end != order.end() && depthBits(*end) == depthBits(*run)) ++end;
            if (end - run > 1)
                std::sort(run, end, [&](std::uint64_t a, std::uint64_t b) {
                    return precedes(surfaces[a & 0xffffffffu].key, surfaces[b & 0xffffffffu].key);
                });
            run = end;
        }
    }

    void composite(int x, int y, const std::vector<HitSurface>& surfaces,
                   std::vector<std::uint64_t>& order) const {
        sortByDepth(surfaces, order);
        // Front to back (`under`, oit/compositing.h) in its transmittance form: colour +=
        // T * premultiplied, T *= 1 - alpha. The only chain from one surface to the next is one
        // multiply, where accumulating alpha costs a subtract, a multiply and an add.
        glm::dvec3 color(0.0);
        double transmittance = 1.0;
        std::uint32_t transparent = 0;
        float opaqueDepth = 1.0f;
        for (const std::uint64_t k : order) {
            const HitSurface& s = surfaces[k & 0xffffffffu];
            color += transmittance * glm::dvec3(s.premultiplied);
            if (s.opaque) {
                transmittance = 0.0;
                opaqueDepth = s.key.depth;
                break;
            }
            transmittance *= 1.0 - s.premultiplied.a;
            ++transparent;
        }
        const glm::dvec4 acc =
            glm::dvec4(color, 1.0 - transmittance) + transmittance * glm::dvec4(background);
        const std::size_t i = image.index(x, y);
        image.color[i] = glm::vec4(acc);
        image.depth[i] = opaqueDepth;
        image.transparentCount[i] = transparent;
    }
};

}  // namespace

ReferenceResult renderReference(const FrameInput& input, const glm::vec4& background,
                                const ReferenceOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const Executor executor(options.threads);
    ReferenceResult result;
    ReferenceStats& stats = result.stats;
    stats.width = input.view.width;
    stats.height = input.view.height;
    stats.threads = options.threads;

    // The rasterizer's own geometry stages give the triangles to trace: clipped, culled and
    // snapped exactly as the strategies see them.
    PipelineTimings timings;
    PreparedFrame frame;
    prepareFrame(input, executor, timings, frame);
    stats.triangles = frame.triangles.size();
    const auto buildStart = std::chrono::steady_clock::now();
    const EmbreeScene scene(snappedWorldTriangles(frame.triangles, input.view), options.threads);
    stats.buildMs = msSince(buildStart);

    result.image = Image(input.view.width, input.view.height);
    result.edgeAmbiguous.assign(result.image.color.size(), 0);
    const VertexAdjacency adjacency(frame.triangles);
    const PixelTracer tracer{input,
                             frame.triangles,
                             adjacency,
                             scene,
                             glm::inverse(glm::dmat4(input.view.clipFromWorld())),
                             glm::dmat4(input.view.clipFromWorld()),
                             input.view.eyeWorld(),
                             background,
                             options,
                             result.image,
                             result.edgeAmbiguous,
                             result.debugHits};
    const TileGrid grid = TileGrid::forViewport(input.view.width, input.view.height);
    std::vector<PixelTracer::Counters> counters(std::size_t(grid.tileCount()));
    const auto traceStart = std::chrono::steady_clock::now();
    executor.parallelFor(counters.size(), [&](std::size_t tile) {
        const TileRect r = grid.rect(int(tile));
        std::vector<EmbreeHit> hits[8];
        std::vector<HitSurface> surfaces;
        std::vector<std::uint32_t> neighbours;
        std::vector<std::uint64_t> order;
        glm::vec3 origins[8], directions[8];
        // Packets of 8 neighbouring rays along a row (Embree's coherent packet traversal).
        for (int y = r.y0; y < r.y1; ++y)
            for (int x0 = r.x0; x0 < r.x1; x0 += 8) {
                const int count = std::min(8, r.x1 - x0);
                for (int i = 0; i < count; ++i) {
                    tracer.primaryRay(x0 + i, y, origins[i], directions[i]);
                    hits[i].clear();
                }
                // A little past the far plane: window depth, not Embree's tfar, clips.
                scene.allHits(origins, directions, count, 1.0f + 1e-4f, hits);
                for (int i = 0; i < count; ++i)
                    tracer.resolve(x0 + i, y, origins[i], directions[i], hits[i], surfaces,
                                   neighbours, order, counters[tile]);
            }
    });
    stats.traceMs = msSince(traceStart);
    stats.rays = std::uint64_t(input.view.width) * std::uint64_t(input.view.height);
    for (const PixelTracer::Counters& c : counters) {
        stats.hits += c.hits;
        stats.duplicateHits += c.duplicates;
        stats.rejectedHits += c.rejected;
        stats.surfaces += c.surfaces;
        stats.edgeAmbiguousPixels += c.ambiguous;
        stats.edgeSamples += c.edgeSamples;
        stats.completedSurfaces += c.completed;
        stats.worstDepthDifference = std::max(stats.worstDepthDifference, c.worstDepth);
    }
    stats.totalMs = msSince(start);
    return result;
}

}  // namespace oitref
