// The top-left fill rule: shared edges cover each pixel centre exactly once.
#include "tests/support/raster_harness.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace oitref::test {
namespace {

// Every pixel whose centre lies in [x0, x1) x [y0, y1) must be covered once, others never.
void expectCoveredOnce(const CoverageResult& r, int x0, int y0, int x1, int y1) {
    int holes = 0, doubles = 0, outside = 0;
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            const bool inside = x >= x0 && x < x1 && y >= y0 && y < y1;
            const int c = r.at(x, y);
            if (inside && c == 0) ++holes;
            if (c > 1) ++doubles;
            if (!inside && c > 0) ++outside;
        }
    EXPECT_EQ(holes, 0) << "pixels never covered";
    EXPECT_EQ(doubles, 0) << "pixels covered more than once";
    EXPECT_EQ(outside, 0) << "pixels covered outside the region";
}

TEST(FillRule, SquareFanCoversEachPixelOnce) {
    const View view = identityView(64, 64);
    // A fan around an off-grid centre; rim points on the square's boundary [8, 56]^2, some of
    // them at pixel centres and some between, so that inner edges cross centres exactly.
    std::vector<glm::vec3> p = {ndcFromWindow(view, 31.3, 27.9)};
    const double rim[][2] = {{8, 8},   {20.5, 8},  {32, 8},  {56, 8}, {56, 30.5},
                             {56, 56}, {40.5, 56}, {21, 56}, {8, 56}, {8, 32.5}};
    for (const auto& q : rim) p.push_back(ndcFromWindow(view, q[0], q[1]));
    std::vector<std::uint32_t> idx;
    const auto n = std::uint32_t(std::size(rim));
    for (std::uint32_t i = 0; i < n; ++i) idx.insert(idx.end(), {0, 1 + i, 1 + (i + 1) % n});
    const SimpleFrame f = simpleFrame(view, p, idx);
    expectCoveredOnce(rasterizeCoverage(f.input()), 8, 8, 56, 56);
}

// A jittered grid mesh: every interior vertex moves to a random half-pixel position, so many
// edges run exactly through pixel centres; the outer rim stays on the rectangle.
TEST(FillRule, RandomGridMeshesHaveNoHolesOrOverlaps) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
        std::mt19937 rng(seed);
        const int n = 6;
        const double x0 = 4, y0 = 6, size = 48, cell = size / n;
        const View view = identityView(64, 64);
        std::vector<glm::vec3> p;
        std::uniform_int_distribution<int> jitter(-3, 3);  // in half pixels
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                double x = x0 + i * cell, y = y0 + j * cell;
                if (i > 0 && i < n) x += 0.5 * jitter(rng);
                if (j > 0 && j < n) y += 0.5 * jitter(rng);
                p.push_back(ndcFromWindow(view, x, y));
            }
        std::vector<std::uint32_t> idx;
        std::bernoulli_distribution flip(0.5);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                if (flip(rng))
                    idx.insert(idx.end(), {a, b, d, a, d, c});  // split one way
                else
                    idx.insert(idx.end(), {a, b, c, b, d, c});  // or the other
            }
        const SimpleFrame f = simpleFrame(view, p, idx);
        SCOPED_TRACE("seed " + std::to_string(seed));
        expectCoveredOnce(rasterizeCoverage(f.input()), 4, 6, 52, 54);
    }
}

TEST(FillRule, SameResultWithEveryThreadCount) {
    const View view = identityView(200, 150);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-20, 220);
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    for (std::uint32_t t = 0; t < 300; ++t) {
        for (int k = 0; k < 3; ++k) p.push_back(ndcFromWindow(view, u(rng), u(rng)));
        idx.insert(idx.end(), {3 * t, 3 * t + 1, 3 * t + 2});
    }
    const SimpleFrame f = simpleFrame(view, p, idx);
    const CoverageResult r0 = rasterizeCoverage(f.input(), 0);
    const CoverageResult r2 = rasterizeCoverage(f.input(), 2);
    EXPECT_EQ(r0.count, r2.count);
    EXPECT_EQ(r0.raster.generated, r2.raster.generated);
}

}  // namespace
}  // namespace oitref::test
