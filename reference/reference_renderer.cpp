// The ground-truth frame (reference_renderer.h): the rasterizer's geometry stages, a cover per
// set-up triangle for Embree, then per pixel the candidates Embree reports, the fill rule's
// verdict on each, shading, the depth sort and the double composite; and the edge-ambiguous
// mask on the side.
#include "reference_renderer.h"

#include "cover.h"
#include "edge_ambiguity.h"
#include "embree_scene.h"

#include "raster/binner.h"
#include "raster/executor.h"
#include "raster/limits.h"
#include "raster/tile_progress.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>

namespace oitref {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

struct Covers {
    std::vector<glm::vec3> vertices;  // three per set-up triangle, in its order: pixels, depth
    std::uint64_t inflated = 0, strip = 0, box = 0;
};

// One cover per set-up triangle, built in parallel in fixed-size chunks (the result does not
// depend on the thread count).
Covers buildCovers(std::span<const SetupTriangle> triangles, int width, int height,
                   const Executor& executor) {
    std::vector<CoverTriangle> covers(triangles.size());
    executor.parallelForChunks(triangles.size(), 4096, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            covers[i] = coverTriangle(triangles[i], width, height);
    });
    Covers out;
    out.vertices.reserve(3 * covers.size());
    const float s = 1.0f / float(limits::kSubPixelScale);  // exact: the vertices fit 24 bits
    for (std::size_t t = 0; t < covers.size(); ++t) {
        const CoverTriangle& c = covers[t];
        // Each cover lies flat at its triangle's nearest window depth: the BVH then separates
        // layers in depth, which made the engine's traversal 10 % faster than one plane for
        // all; the edge tests only see x and y (docs/reference.md).
        const std::array<float, 3>& depth = triangles[t].windowDepth;
        const float z = std::min({depth[0], depth[1], depth[2]});
        switch (c.kind) {
        case CoverTriangle::Kind::Inflated: ++out.inflated; break;
        case CoverTriangle::Kind::Strip: ++out.strip; break;
        case CoverTriangle::Kind::Box: ++out.box; break;
        }
        for (std::size_t k = 0; k < 3; ++k)
            out.vertices.emplace_back(float(c.x[k]) * s, float(c.y[k]) * s, z);
    }
    return out;
}

// A shaded surface of the pixel being resolved.
struct HitSurface {
    DepthKey key;
    std::uint32_t triangle;
    glm::dvec4 premultiplied;
    float brightest;  // largest colour channel before premultiplication
    bool opaque;
};

struct PixelTracer {
    const FrameInput& input;
    const std::vector<SetupTriangle>& triangles;
    const glm::vec3 eye;
    const glm::dvec4 background;
    const ReferenceOptions& options;
    ReferenceResult& result;

    struct Counters {
        std::uint64_t candidates = 0, duplicates = 0, notOwned = 0, owned = 0, discarded = 0,
                      surfaces = 0;
    };
    struct Scratch {
        std::vector<HitSurface> surfaces;
        std::vector<std::uint64_t> order;
    };

    // Everything after traversal for pixel (x, y), whose centre's candidates (set-up triangle
    // indices) Embree reported.
    void resolve(int x, int y, const std::vector<std::uint32_t>& candidates, Scratch& scratch,
                 Counters& c) const {
        const std::int64_t px = std::int64_t{x} * limits::kSubPixelScale + limits::kHalfPixel;
        const std::int64_t py = std::int64_t{y} * limits::kSubPixelScale + limits::kHalfPixel;
        const bool debug = options.debugPixel && *options.debugPixel == glm::ivec2(x, y);
        std::vector<HitSurface>& surfaces = scratch.surfaces;
        surfaces.clear();
        c.candidates += candidates.size();
        for (const std::uint32_t i : candidates) {
            const SetupTriangle& t = triangles[i];
            // Ownership by the rasterizer's own fixed-point test and top-left rule: a sample
            // on an edge shared by two triangles belongs to exactly one of them.
            std::int64_t e[3];
            if (!ownsSample(t, px, py, e)) {
                ++c.notOwned;
                if (debug) record(i, e, 0.0f, DebugCandidate::Fate::NotOwned);
                continue;
            }
            ++c.owned;
            const std::size_t before = surfaces.size();
            const float depth = shade(i, x, y, e, surfaces);
            const bool kept = surfaces.size() > before;
            c.discarded += kept ? 0 : 1;
            if (debug)
                record(i, e, depth,
                       kept ? DebugCandidate::Fate::Owned : DebugCandidate::Fate::Discarded);
        }
        sortByDepth(surfaces, scratch.order);
        c.duplicates += dropDuplicates(surfaces, scratch.order);
        c.surfaces += scratch.order.size();
        composite(x, y, surfaces, scratch.order);
        if (debug)
            std::stable_sort(result.debugCandidates.begin(), result.debugCandidates.end(),
                             [](const DebugCandidate& a, const DebugCandidate& b) {
                                 return a.triangle < b.triangle;
                             });
    }

    void record(std::uint32_t i, const std::int64_t e[3], float depth,
                DebugCandidate::Fate fate) const {
        const SetupTriangle& t = triangles[i];
        for (const DebugCandidate& d : result.debugCandidates)
            if (d.triangle == i) fate = DebugCandidate::Fate::Duplicate;
        result.debugCandidates.push_back(
            {i, t.drawIndex, t.primitiveIndex, {e[0], e[1], e[2]}, t.bias, depth, fate});
    }

    // Shades triangle `index` at pixel (x, y), whose unbiased edge values are e, exactly as the
    // rasterizer does, and appends the surface unless the material discards it. Returns the
    // window depth.
    float shade(std::uint32_t index, int x, int y, const std::int64_t e[3],
                std::vector<HitSurface>& surfaces) const {
        const SetupTriangle& t = triangles[index];
        FragmentInput in;
        in.pixel = {x, y};
        // Window depth from the same screen-space plane, with the same float arithmetic as the
        // rasterizer's row loop (tile_rasterizer.h rowDepths): identical sort keys on both sides.
        const float invArea = 1.0f / static_cast<float>(t.area2);
        const float l1 = static_cast<float>(e[1]) * invArea,
                    l2 = static_cast<float>(e[2]) * invArea;
        const float z0 = t.windowDepth[0];
        in.windowDepth = planeDepth(z0, t.windowDepth[1] - z0, t.windowDepth[2] - z0, l1, l2);
        in.frontFacing = t.frontFacing;
        in.drawIndex = t.drawIndex;
        in.primitiveIndex = t.primitiveIndex;
        in.objectId = t.objectId;
        in.eye = eye;
        const ShadedFragment f = std::visit(
            [&](const auto& m) {
                if (readsAttributes(m)) interpolateAttributes(t, l1, l2, in);
                fillQuads(m, t, in);
                return oitref::shade(m, in, *input.lights, eye);
            },
            input.materials[t.materialIndex]);
        if (f.discarded) return in.windowDepth;
        const bool opaque = options.allOpaque || f.opaque();
        const double a = opaque ? 1.0 : std::clamp(double(f.alpha), 0.0, 1.0);
        const float brightest =
            std::max({std::abs(f.color.r), std::abs(f.color.g), std::abs(f.color.b)});
        surfaces.push_back({{in.windowDepth, t.drawIndex, t.primitiveIndex},
                            index,
                            glm::dvec4(glm::dvec3(f.color) * a, a),
                            brightest,
                            opaque});
        return in.windowDepth;
    }

    // Sorts the surfaces by the design's total order, through 64-bit keys (depth bits, index):
    // window depths are in [0, 1], whose float bits order as unsigned integers (+ 0.0f turns
    // -0 into +0), and sorting integers costs a fraction of sorting the surfaces (10 % of the
    // reference's time on planes-64). Runs of equal depth are then ordered by the full key and
    // the set-up triangle, which puts any repeated report of one triangle next to itself.
    static void sortByDepth(const std::vector<HitSurface>& surfaces,
                            std::vector<std::uint64_t>& order) {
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
                    const HitSurface &sa = surfaces[a & 0xffffffffu],
                                     &sb = surfaces[b & 0xffffffffu];
                    if (precedes(sa.key, sb.key)) return true;
                    if (precedes(sb.key, sa.key)) return false;
                    return sa.triangle < sb.triangle;
                });
            run = end;
        }
    }

    // Embree reports a triangle once per ray (no spatial splits), but a repeat would composite
    // a surface twice: drop it. Returns the number dropped.
    static std::uint64_t dropDuplicates(const std::vector<HitSurface>& surfaces,
                                        std::vector<std::uint64_t>& order) {
        const auto triangleOf = [&](std::uint64_t k) { return surfaces[k & 0xffffffffu].triangle; };
        std::size_t kept = 0;
        for (std::size_t i = 0; i < order.size(); ++i)
            if (kept == 0 || triangleOf(order[kept - 1]) != triangleOf(order[i]))
                order[kept++] = order[i];
        const std::size_t dropped = order.size() - kept;
        order.resize(kept);
        return dropped;
    }

    void composite(int x, int y, const std::vector<HitSurface>& surfaces,
                   const std::vector<std::uint64_t>& order) const {
        // Front to back (`under`, oit/compositing.h) in its transmittance form: colour +=
        // T * premultiplied, T *= 1 - alpha. The only chain from one surface to the next is one
        // multiply, where accumulating alpha costs a subtract, a multiply and an add.
        glm::dvec4 color(0.0);
        double transmittance = 1.0;
        std::uint32_t transparent = 0;
        float opaqueDepth = 1.0f, brightest = 0.0f;
        glm::dvec4 magnitude = glm::abs(background);
        std::vector<ReferenceSurface>* kept =
            options.recordSurfaces ? &result.surfaces[result.image.index(x, y)] : nullptr;
        for (const std::uint64_t k : order) {
            const HitSurface& s = surfaces[k & 0xffffffffu];
            if (kept) kept->push_back({s.triangle, s.key, glm::vec4(s.premultiplied), s.opaque});
            const glm::dvec4 contribution = transmittance * s.premultiplied;
            color += contribution;
            magnitude += glm::abs(contribution);
            brightest = std::max(brightest, s.brightest);
            if (s.opaque) {
                transmittance = 0.0;
                opaqueDepth = s.key.depth;
                break;
            }
            transmittance *= 1.0 - s.premultiplied.a;
            ++transparent;
        }
        if (kept)  // the surfaces behind the first opaque one too
            for (std::size_t i = kept->size(); i < order.size(); ++i) {
                const HitSurface& s = surfaces[order[i] & 0xffffffffu];
                kept->push_back({s.triangle, s.key, glm::vec4(s.premultiplied), s.opaque});
            }
        const std::size_t i = result.image.index(x, y);
        result.image.color[i] = glm::vec4(color + transmittance * background);
        result.image.depth[i] = opaqueDepth;
        result.image.transparentCount[i] = transparent;
        result.magnitude[i] = float(std::max({magnitude.r, magnitude.g, magnitude.b, magnitude.a}));
        result.brightest[i] =
            std::max({brightest, std::abs(float(background.r)), std::abs(float(background.g)),
                      std::abs(float(background.b))});
    }
};

}  // namespace

ReferenceResult renderReference(const FrameInput& input, const glm::vec4& background,
                                const ReferenceOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const Executor executor(options.threads);
    ReferenceResult result;
    ReferenceStats& stats = result.stats;
    const int width = input.view.width, height = input.view.height;
    stats.width = width;
    stats.height = height;
    stats.threads = options.threads;

    // The rasterizer's own geometry stages give the triangles: clipped, culled and snapped
    // exactly as the strategies see them.
    PipelineTimings timings;
    PreparedFrame frame;
    prepareFrame(input, executor, timings, frame);
    stats.triangles = frame.triangles.size();
    stats.nonFinite = frame.counters.nonFinite;
    const auto buildStart = std::chrono::steady_clock::now();
    const Covers covers = buildCovers(frame.triangles, width, height, executor);
    const EmbreeScene scene(covers.vertices, options.threads);
    stats.buildMs = msSince(buildStart);
    stats.embreeVersion = scene.version();
    stats.coversInflated = covers.inflated;
    stats.coversStrip = covers.strip;
    stats.coversBox = covers.box;

    result.image = Image(width, height);
    const std::size_t pixels = result.image.color.size();
    result.magnitude.assign(pixels, 0.0f);
    result.brightest.assign(pixels, 0.0f);
    if (options.recordSurfaces) result.surfaces.resize(pixels);
    const PixelTracer tracer{
        input, frame.triangles, input.view.eyeWorld(), glm::dvec4(background), options, result};
    const TileGrid grid = TileGrid::forViewport(width, height);
    std::vector<PixelTracer::Counters> counters(std::size_t(grid.tileCount()));
    const auto traceStart = std::chrono::steady_clock::now();
    if (options.progress) options.progress->plan(counters.size());
    executor.parallelFor(counters.size(), [&](std::size_t tile) {
        const TileRect r = grid.rect(int(tile));
        std::vector<std::uint32_t> found[8];
        PixelTracer::Scratch scratch;
        glm::vec2 centres[8];
        // Packets of 8 neighbouring pixel centres along a row (Embree's coherent packets).
        for (int y = r.y0; y < r.y1; ++y)
            for (int x0 = r.x0; x0 < r.x1; x0 += 8) {
                const int count = std::min(8, r.x1 - x0);
                for (int i = 0; i < count; ++i) {
                    centres[i] = glm::vec2(float(x0 + i) + 0.5f, float(y) + 0.5f);
                    found[i].clear();
                }
                scene.trianglesAt(centres, count, found);
                // Embree's primitive ids are the set-up triangles' indices.
                for (int i = 0; i < count; ++i)
                    tracer.resolve(x0 + i, y, found[i], scratch, counters[tile]);
            }
        if (options.progress) options.progress->tileDone();
    });
    stats.traceMs = msSince(traceStart);
    stats.pixels = pixels;
    for (const PixelTracer::Counters& c : counters) {
        stats.candidates += c.candidates;
        stats.duplicates += c.duplicates;
        stats.notOwned += c.notOwned;
        stats.owned += c.owned;
        stats.discarded += c.discarded;
        stats.surfaces += c.surfaces;
    }

    const auto maskStart = std::chrono::steady_clock::now();
    result.edgeAmbiguous = edgeAmbiguousMask(frame.triangles, width, height, executor);
    stats.maskMs = msSince(maskStart);
    stats.edgeAmbiguousPixels = std::uint64_t(
        std::count(result.edgeAmbiguous.begin(), result.edgeAmbiguous.end(), std::uint8_t{1}));
    stats.totalMs = msSince(start);
    return result;
}

}  // namespace oitref
