// The geometry stage: 4096-triangle chunks set up in parallel (finite check, clipping into fans,
// setup, counters), then joined in submission order (geometry_stage.h).
#include "geometry_stage.h"

#include "executor.h"

#include <algorithm>
#include <cmath>

namespace oitref {

namespace {

void count(SetupOutcome o, GeometryCounters& c) {
    switch (o) {
    case SetupOutcome::Emitted: ++c.emitted; break;
    case SetupOutcome::Culled: ++c.culled; break;
    case SetupOutcome::Degenerate: ++c.degenerate; break;
    case SetupOutcome::OutsideViewport: ++c.outsideViewport; break;
    }
}

void setupChunk(const Draw& draw, std::uint32_t drawIndex, const std::vector<ClipVertex>& verts,
                const Material& material, int width, int height, const GuardBand& band,
                GeometryChunk& chunk) {
    const Mesh& mesh = *draw.mesh;
    const CullMode cull = base(material).cull;
    const bool faceNormals = mesh.normals.empty();
    chunk.out.clear();
    chunk.counters = {};
    chunk.out.reserve(chunk.endTriangle - chunk.firstTriangle);  // exact unless clipping adds
    SetupTriangle tri;
    tri.drawIndex = drawIndex;
    tri.materialIndex = draw.materialIndex;
    tri.objectId = draw.objectId;
    for (std::size_t t = chunk.firstTriangle; t < chunk.endTriangle; ++t) {
        ++chunk.counters.trianglesIn;
        ClipVertex v[3] = {verts[mesh.indices[3 * t]], verts[mesh.indices[3 * t + 1]],
                           verts[mesh.indices[3 * t + 2]]};
        if (!allFinite(v[0].clip) || !allFinite(v[1].clip) || !allFinite(v[2].clip)) {
            ++chunk.counters.nonFinite;
            continue;
        }
        if (faceNormals) {
            const glm::vec3 n = glm::cross(v[1].world - v[0].world, v[2].world - v[0].world);
            v[0].normal = v[1].normal = v[2].normal = n;
        }
        tri.primitiveIndex = static_cast<std::uint32_t>(t);
        if (insideAllPlanes(v[0], v[1], v[2], band)) {
            const SetupOutcome o = setupTriangle(v[0], v[1], v[2], width, height, cull, tri);
            count(o, chunk.counters);
            if (o == SetupOutcome::Emitted) chunk.out.push_back(tri);
            continue;
        }
        ++chunk.counters.clipped;
        const ClippedPolygon poly = clipTriangle(v[0], v[1], v[2], band);
        if (poly.count == 0) {
            ++chunk.counters.degenerate;
            continue;
        }
        // A fan over the convex polygon; its inner edges are shared exactly, so the fill rule
        // covers each pixel of the polygon once.
        for (int i = 1; i + 1 < poly.count; ++i) {
            const SetupOutcome o = setupTriangle(poly.vertices[0], poly.vertices[i],
                                                 poly.vertices[i + 1], width, height, cull, tri);
            count(o, chunk.counters);
            if (o == SetupOutcome::Emitted) chunk.out.push_back(tri);
        }
    }
}

}  // namespace

void runGeometryStage(std::span<const Draw> draws,
                      const std::vector<std::vector<ClipVertex>>& vertices,
                      std::span<const Material> materials, int width, int height,
                      const Executor& executor, std::vector<GeometryChunk>& chunks,
                      std::vector<SetupTriangle>& result, GeometryCounters& counters) {
    // Fixed-size chunks: the split, and so the output order, does not depend on threads.
    constexpr std::size_t kChunk = 4096;
    std::size_t chunkCount = 0;
    for (const Draw& draw : draws) chunkCount += (draw.mesh->triangleCount() + kChunk - 1) / kChunk;
    chunks.resize(chunkCount);  // existing chunks keep their output memory
    std::size_t c = 0;
    for (std::uint32_t d = 0; d < draws.size(); ++d) {
        const std::size_t n = draws[d].mesh->triangleCount();
        for (std::size_t b = 0; b < n; b += kChunk, ++c) {
            chunks[c].draw = d;
            chunks[c].firstTriangle = b;
            chunks[c].endTriangle = std::min(b + kChunk, n);
        }
    }
    const GuardBand band = GuardBand::forViewport(width, height);
    executor.parallelFor(chunks.size(), [&](std::size_t i) {
        GeometryChunk& chunk = chunks[i];
        const Draw& draw = draws[chunk.draw];
        setupChunk(draw, chunk.draw, vertices[chunk.draw], materials[draw.materialIndex], width,
                   height, band, chunk);
    });
    // The join, in parallel too: each chunk's triangles copied to its place. On the grid of
    // 131,072 small triangles a serial copy was most of the stage on 2 threads.
    std::size_t total = 0;
    for (GeometryChunk& chunk : chunks) {
        chunk.offset = total;
        total += chunk.out.size();
        counters += chunk.counters;
    }
    result.resize(total);  // no construction when a frame has as many as the one before
    executor.parallelFor(chunks.size(), [&](std::size_t i) {
        std::copy(chunks[i].out.begin(), chunks[i].out.end(),
                  result.begin() + std::ptrdiff_t(chunks[i].offset));
    });
}

}  // namespace oitref
