// The run interface of the tile rasterizer (SpanSink, raster/fragment_sink.h): a sink that takes
// runs of uniform fragments with writeSpan must see exactly the fragments, keys, barycentrics
// and counts that write() sees fragment by fragment, also where depth tests break rows into
// several runs and where triangles reach far into the guard band (edge values near 2^49, which
// the row's depth loop computes in double).
#include "tests/support/raster_harness.h"

#include "raster/limits.h"
#include "raster/triangle_setup.h"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <tuple>
#include <vector>

namespace oitref::test {
namespace {

struct Record {
    int tile, local;
    DepthKey key;
    float l1, l2;
    std::uint32_t triangle;
    bool operator==(const Record&) const = default;
};

// A depth test that drops about a third of the fragments, as a pure function of the fragment.
bool pseudoRandomTest(int local, const DepthKey& key) {
    std::uint32_t h = std::bit_cast<std::uint32_t>(key.depth) * 2654435761u;
    h ^= std::uint32_t(local) * 40503u + key.primitiveIndex * 97u + key.drawIndex;
    h ^= h >> 15;
    return h % 3 != 0;
}

struct FragmentSink {
    std::vector<Record>& records;
    int tile;
    bool accepts(Opacity) const { return true; }
    bool test(int local, const DepthKey& key) const { return pseudoRandomTest(local, key); }
    template <class F> bool write(int local, const DepthKey& key, const F& f) {
        records.push_back({tile, local, key, f.l1, f.l2, f.triangle});
        return true;
    }
};

struct RunSink : FragmentSink {
    int& runs;
    int writeSpan(const UniformSpan& span) {
        ++runs;
        for (int k = span.lo; k <= span.hi; ++k)
            records.push_back(
                {tile, span.local + k, span.key(k), span.l1[k], span.l2[k], span.index});
        return span.size();
    }
};
static_assert(SpanSink<RunSink> && !SpanSink<FragmentSink>);

// Random triangles, some reaching far outside the viewport, at random depths.
SimpleFrame randomTriangles(std::uint32_t seed, float reach) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> xy(-reach, reach), z(-0.9f, 0.9f);
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    for (std::uint32_t i = 0; i < 300; ++i) {
        for (int v = 0; v < 3; ++v) positions.push_back({xy(rng), xy(rng), z(rng)});
        indices.insert(indices.end(), {3 * i, 3 * i + 1, 3 * i + 2});
    }
    return simpleFrame(identityView(197, 131), positions, indices);
}

std::tuple<std::vector<Record>, RasterCounters, int> rasterize(const SimpleFrame& scene,
                                                               bool runs) {
    const Executor executor(0);
    PipelineTimings timings;
    PreparedFrame frame;
    prepareFrame(scene.input(), executor, timings, frame);
    std::vector<Record> records;
    int spans = 0;
    const RasterCounters counters = runTiles(
        frame, executor,
        [&](TileWork& work) {
            if (runs) {
                RunSink sink{{records, work.tileIndex}, spans};
                work.rasterize(sink);
            } else {
                FragmentSink sink{records, work.tileIndex};
                work.rasterize(sink);
            }
        },
        timings);
    return {records, counters, spans};
}

TEST(SpanSink, RunsGiveTheFragmentsOfPerFragmentWrites) {
    for (const float reach : {1.2f, 40.0f, 2000.0f}) {
        const SimpleFrame scene = randomTriangles(7, reach);
        const auto [expected, expectedCounters, none] = rasterize(scene, false);
        const auto [got, counters, spans] = rasterize(scene, true);
        ASSERT_GT(expected.size(), 1000u) << "reach " << reach;
        EXPECT_TRUE(got == expected) << "reach " << reach;
        EXPECT_EQ(counters.generated, expectedCounters.generated);
        EXPECT_EQ(counters.depthPassed, expectedCounters.depthPassed);
        EXPECT_EQ(counters.stored, expectedCounters.stored);
        EXPECT_EQ(counters.stored, got.size());
        // The test breaks rows: runs are many, and shorter than rows.
        EXPECT_GT(spans, 100);
        EXPECT_LT(std::size_t(spans), got.size());
    }
}

using PixelRecord = std::tuple<glm::ivec2, DepthKey, float, float, std::uint32_t>;

struct PixelSink {
    std::vector<PixelRecord>& out;
    bool accepts(Opacity) const { return true; }
    bool test(int, const DepthKey&) const { return true; }
    template <class F> bool write(int, const DepthKey& key, const F& f) {
        out.emplace_back(f.input.pixel, key, f.l1, f.l2, f.triangle);
        return true;
    }
};

// The row loop computes edge values in double and converts them to float: the bits of the
// int64 edge values converted directly, pixel by pixel (triangle_setup.h's ownsSample).
TEST(SpanSink, RowDepthsHaveTheBitsOfThePerPixelFormula) {
    for (const float reach : {1.2f, 2000.0f}) {
        const SimpleFrame scene = randomTriangles(11, reach);
        const Executor executor(0);
        PipelineTimings timings;
        PreparedFrame frame;
        prepareFrame(scene.input(), executor, timings, frame);
        std::vector<PixelRecord> fragments;
        runTiles(
            frame, executor,
            [&](TileWork& work) {
                PixelSink sink{fragments};
                work.rasterize(sink);
            },
            timings);
        ASSERT_GT(fragments.size(), 1000u);
        for (const auto& [pixel, key, l1, l2, triangle] : fragments) {
            const SetupTriangle& t = frame.triangles[triangle];
            std::int64_t e[3];
            const std::int64_t s = limits::kSubPixelScale;
            ASSERT_TRUE(ownsSample(t, pixel.x * s + limits::kHalfPixel,
                                   pixel.y * s + limits::kHalfPixel, e));
            const float invArea = 1.0f / static_cast<float>(t.area2);
            const float m1 = static_cast<float>(e[1]) * invArea;
            const float m2 = static_cast<float>(e[2]) * invArea;
            const float z0 = t.windowDepth[0];
            const float depth = z0 + m1 * (t.windowDepth[1] - z0) + m2 * (t.windowDepth[2] - z0);
            ASSERT_EQ(std::bit_cast<std::uint32_t>(l1), std::bit_cast<std::uint32_t>(m1));
            ASSERT_EQ(std::bit_cast<std::uint32_t>(l2), std::bit_cast<std::uint32_t>(m2));
            ASSERT_EQ(std::bit_cast<std::uint32_t>(key.depth), std::bit_cast<std::uint32_t>(depth));
        }
    }
}

// A sample on the edge opposite the one vertex at depth 1 (the others at 0): the plane gives 1 -
// l1 - l2, which float rounding takes below 0 for some edge values, where the depth key would
// sort as the farthest. planeDepth clamps to [0, 1], for the rasterizer and the ground truth.
TEST(PlaneDepth, StaysInTheUnitRangeOnEdges) {
    int negative = 0, outside = 0;
    for (std::int64_t area2 = 1000; area2 < 400000; area2 += 997)
        for (std::int64_t e1 = 1; e1 < area2; e1 += area2 / 61 + 1) {
            const float inv = 1.0f / float(area2);
            const float l1 = float(e1) * inv, l2 = float(area2 - e1) * inv;
            negative += 1.0f + l1 * -1.0f + l2 * -1.0f < 0.0f;
            const float z = planeDepth(1.0f, -1.0f, -1.0f, l1, l2);
            outside += !(z >= 0.0f && z <= 1.0f);
        }
    EXPECT_GT(negative, 0) << "the unclamped plane must leave [0, 1] for the test to mean anything";
    EXPECT_EQ(outside, 0);
}

}  // namespace
}  // namespace oitref::test
