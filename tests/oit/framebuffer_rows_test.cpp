// The SIMD row kernels (oit/framebuffer_rows.h) give the bits of the scalar operations at every
// Highway target this machine runs: against a per-pixel oracle on random rows built to break
// them (ties in depth, draw and primitive index, NaN and infinite depths, colours past 1, NaN
// colours, every length and offset), and on whole images of the framebuffer strategies at
// every thread count, against the rasterizer's per-fragment path.
#include "oit/compositing.h"
#include "oit/framebuffer_rows.h"
#include "oit/renderer.h"
#include "oit/wboit_weights.h"
#include "raster/depth_order.h"
#include "raster/limits.h"
#include "raster/simd_target.h"
#include "raster/triangle_setup.h"
#include "scenes/scene_loader.h"
#include "tests/support/uniform_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace oitref {
namespace {

// Restores Highway's own choice of target when a test ends, whatever it asserted.
struct TargetGuard {
    ~TargetGuard() { useSimdTarget(""); }
};

constexpr int kPixels = 64 + limits::kSimdPad;

// One row's worth of tile state, as plain arrays the oracle reads pixel by pixel.
struct Row {
    float r[kPixels], g[kPixels], b[kPixels], a[kPixels];
    std::uint32_t count[kPixels];
    float keyDepth[kPixels];
    std::uint32_t keyDraw[kPixels], keyPrimitive[kPixels];

    RowTargets targets(int first) {
        return {r + first,     g + first,        b + first,       a + first,
                count + first, keyDepth + first, keyDraw + first, keyPrimitive + first};
    }
    bool operator==(const Row& o) const { return std::memcmp(this, &o, sizeof(Row)) == 0; }
};

float pick(std::mt19937& rng, std::initializer_list<float> special, float lo, float hi) {
    std::uniform_int_distribution<int> which(0, int(special.size()) * 2);
    const int i = which(rng);
    if (i < int(special.size())) return special.begin()[i];
    return std::uniform_real_distribution<float>(lo, hi)(rng);
}

Row randomRow(std::mt19937& rng) {
    const float inf = std::numeric_limits<float>::infinity(),
                nan = std::numeric_limits<float>::quiet_NaN();
    Row row;
    std::uniform_int_distribution<std::uint32_t> index(0, 3);
    for (int i = 0; i < kPixels; ++i) {
        row.r[i] = pick(rng, {0.0f, 1.0f, 2.5f, nan}, 0.0f, 1.5f);
        row.g[i] = pick(rng, {0.0f, 1.0f}, 0.0f, 1.0f);
        row.b[i] = pick(rng, {-0.0f, 0.75f}, 0.0f, 1.0f);
        row.a[i] = pick(rng, {0.0f, 1.0f}, 0.0f, 1.0f);
        row.count[i] = index(rng);
        row.keyDepth[i] = pick(rng, {0.5f, inf, -inf, nan, 0.25f, 0.0f, -0.0f}, 0.0f, 1.0f);
        row.keyDraw[i] = index(rng) == 0 ? 0xFFFFFFFFu : index(rng);
        row.keyPrimitive[i] = index(rng) == 0 ? 0xFFFFFFFFu : index(rng);
    }
    return row;
}

// Fragment k's window depth, as the scalar row loop computes it (tile_rasterizer.h's rowDepths).
float depthOf(const RowFragments& f, int k) {
    return f.plane.depth(f.plane.l1(f.lo + k), f.plane.l2(f.lo + k));
}

// The scalar path's operations on pixel i (the sinks' per-fragment write(): framebuffer_blend.h,
// tile_targets.h).
void oracle(RowOp op, Row& row, int i, const RowFragments& f, int k) {
    const DepthKey key{depthOf(f, k), f.drawIndex, f.primitiveIndex};
    if (!precedesWithoutBranches(key, {row.keyDepth[i], row.keyDraw[i], row.keyPrimitive[i]}))
        return;
    const glm::vec4 c{row.r[i], row.g[i], row.b[i], row.a[i]};
    glm::vec4 out = c;
    switch (op) {
    case RowOp::Count: return;
    case RowOp::Opaque: out = glm::vec4(glm::vec3(f.source), 1.0f); break;
    case RowOp::Over: out = compositing::over(f.source, c); break;
    case RowOp::Additive: out = compositing::additive(c, f.source); break;
    case RowOp::Multiplicative: out = compositing::multiplicative(c, f.source); break;
    }
    row.r[i] = out.r;
    row.g[i] = out.g;
    row.b[i] = out.b;
    row.a[i] = out.a;
    if (op != RowOp::Opaque) ++row.count[i];
    if (op == RowOp::Opaque || f.writeKeys) {
        row.keyDepth[i] = key.depth;
        row.keyDraw[i] = key.drawIndex;
        row.keyPrimitive[i] = key.primitiveIndex;
    }
}

TEST(FramebufferRows, EveryTargetGivesTheScalarBits) {
    const TargetGuard guard;
    const std::vector<std::string> targets = simdTargets();
    // Every x86-64 CPU runs at least the scalar fallback and SSSE3: more than one level compares.
    ASSERT_GE(targets.size(), 2u);
    for (const std::string& t : targets) std::printf("SIMD target %s\n", t.c_str());
    const float inf = std::numeric_limits<float>::infinity(),
                nan = std::numeric_limits<float>::quiet_NaN();
    const RowOp ops[] = {RowOp::Count, RowOp::Opaque, RowOp::Over, RowOp::Additive,
                         RowOp::Multiplicative};
    std::mt19937 rng(19);
    int checked = 0, passedSome = 0, failedSome = 0;
    for (int trial = 0; trial < 400; ++trial) {
        Row start = randomRow(rng);
        const int first = std::uniform_int_distribution<int>(0, 63)(rng);
        const int n = std::uniform_int_distribution<int>(1, 64 - first)(rng);
        const int lo = std::uniform_int_distribution<int>(0, 64 - n)(rng);
        std::uniform_int_distribution<std::uint32_t> index(0, 3);
        // Edge values as the rasterizer has them: whole numbers of sub-pixel units, a
        // triangle's doubled area up to 2^kEdgeBits, the barycentrics mostly in [0, 1] along the
        // row, or a depth constant along it; now and then a NaN or an infinite depth slope.
        const double area =
            std::floor(std::ldexp(std::uniform_real_distribution<double>(0.5, 1.0)(rng),
                                  std::uniform_int_distribution<int>(1, limits::kEdgeBits)(rng)));
        std::uniform_real_distribution<double> edge(-0.1 * area, area), step(-area / 32, area / 32);
        const bool flat = trial % 3 == 0;
        const RowPlane plane{std::floor(edge(rng)),
                             flat ? 0.0 : std::floor(step(rng)),
                             std::floor(edge(rng)),
                             flat ? 0.0 : std::floor(step(rng)),
                             1.0f / static_cast<float>(area),
                             pick(rng, {0.0f, -0.0f, 1.0f, nan}, 0.0f, 1.0f),
                             pick(rng, {0.0f, inf}, -1.0f, 1.0f),
                             pick(rng, {0.0f, -inf}, -1.0f, 1.0f)};
        RowFragments f{plane,
                       lo,
                       n,
                       index(rng),
                       index(rng),
                       {pick(rng, {0.0f, 1.0f, nan}, 0.0f, 2.0f), pick(rng, {1.0f}, 0.0f, 1.0f),
                        pick(rng, {0.5f}, 0.0f, 1.0f), pick(rng, {0.0f, 1.0f}, 0.0f, 1.0f)},
                       trial % 2 == 1};
        // Ties: a third of the pixels hold the fragment's own depth, so the draw and primitive
        // indices decide.
        for (int k = 0; k < n; ++k)
            if (index(rng) == 0) start.keyDepth[first + k] = depthOf(f, k);
        for (const RowOp op : ops) {
            Row expected = start;
            int expectedPassed = 0;
            for (int k = 0; k < n; ++k) {
                const Row before = expected;
                oracle(op, expected, first + k, f, k);
                const DepthKey key{depthOf(f, k), f.drawIndex, f.primitiveIndex};
                expectedPassed += precedesWithoutBranches(key, {before.keyDepth[first + k],
                                                                before.keyDraw[first + k],
                                                                before.keyPrimitive[first + k]});
            }
            passedSome += expectedPassed > 0;
            failedSome += expectedPassed < n;
            for (const std::string& target : targets) {
                useSimdTarget(target);
                Row got = start;
                const int passed = blendRow(op, got.targets(first), f);
                ASSERT_EQ(passed, expectedPassed) << target << " trial " << trial;
                ASSERT_TRUE(got == expected) << target << " trial " << trial << " op " << int(op)
                                             << " first " << first << " n " << n;
                ++checked;
            }
        }
    }
    EXPECT_GT(passedSome, 1000);
    EXPECT_GT(failedSome, 1000);
    EXPECT_EQ(checked, 400 * 5 * int(targets.size()));
}

// A random row across a triangle: edge values over a 2^20 area, depths in [0, 1] with slopes of
// either sign.
RowFragments randomTriangleRow(std::mt19937& rng, int n, const glm::vec4& source) {
    std::uniform_int_distribution<std::uint32_t> index(0, 3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double area = 1 << 20;
    const RowPlane plane{std::floor(unit(rng) * area),    std::floor((unit(rng) - 0.5) * 1e4),
                         std::floor(unit(rng) * area),    std::floor((unit(rng) - 0.5) * 1e4),
                         1.0f / static_cast<float>(area), float(unit(rng)),
                         float(unit(rng) - 0.5),          float(unit(rng) - 0.5)};
    return {plane, 0, n, index(rng), index(rng), source, false};
}

// peelRow against precedesWithoutBranches twice per pixel, on random peeled and nearest keys
// (ties included: a third hold the fragment's own depth).
TEST(FramebufferRows, PeelRowGivesTheScalarTests) {
    const TargetGuard guard;
    const std::vector<std::string> targets = simdTargets();
    std::mt19937 rng(23);
    std::uniform_int_distribution<std::uint32_t> index(0, 3);
    int checked = 0, passedSome = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int first = std::uniform_int_distribution<int>(0, 63)(rng);
        const int n = std::uniform_int_distribution<int>(1, 64 - first)(rng);
        const RowFragments f = randomTriangleRow(rng, n, glm::vec4(0.0f));
        Row peeled = randomRow(rng), nearest = randomRow(rng);
        std::uint32_t layer[kPixels];
        for (std::uint32_t& t : layer) t = index(rng);
        for (int k = 0; k < n; ++k) {
            if (index(rng) == 0) peeled.keyDepth[first + k] = depthOf(f, k);
            if (index(rng) == 0) nearest.keyDepth[first + k] = depthOf(f, k);
        }
        Row expectedNearest = nearest;
        std::uint32_t expectedLayer[kPixels];
        std::copy(layer, layer + kPixels, expectedLayer);
        int expectedPassed = 0;
        for (int k = 0; k < n; ++k) {
            const int i = first + k;
            const DepthKey key{depthOf(f, k), f.drawIndex, f.primitiveIndex};
            if (!precedesWithoutBranches(
                    {peeled.keyDepth[i], peeled.keyDraw[i], peeled.keyPrimitive[i]}, key) ||
                !precedesWithoutBranches(
                    key, {nearest.keyDepth[i], nearest.keyDraw[i], nearest.keyPrimitive[i]}))
                continue;
            ++expectedPassed;
            expectedNearest.keyDepth[i] = key.depth;
            expectedNearest.keyDraw[i] = key.drawIndex;
            expectedNearest.keyPrimitive[i] = key.primitiveIndex;
            expectedLayer[i] = 7;
        }
        passedSome += expectedPassed > 0;
        for (const std::string& target : targets) {
            useSimdTarget(target);
            Row gotNearest = nearest;
            std::uint32_t gotLayer[kPixels];
            std::copy(layer, layer + kPixels, gotLayer);
            const PeelRowTargets t{peeled.keyDepth + first,
                                   peeled.keyDraw + first,
                                   peeled.keyPrimitive + first,
                                   gotNearest.keyDepth + first,
                                   gotNearest.keyDraw + first,
                                   gotNearest.keyPrimitive + first,
                                   gotLayer + first};
            ASSERT_EQ(peelRow(t, f, 7, true), expectedPassed) << target << " trial " << trial;
            ASSERT_TRUE(gotNearest == expectedNearest) << target << " trial " << trial;
            ASSERT_TRUE(std::equal(gotLayer, gotLayer + kPixels, expectedLayer)) << target;
            ++checked;
        }
    }
    EXPECT_GT(passedSome, 100);
    EXPECT_EQ(checked, 300 * int(targets.size()));
}

// wboitResolveRow against compositing::weightedResolve per pixel: weights zero, negative, NaN
// and tiny among ordinary ones.
TEST(FramebufferRows, WboitResolveGivesTheScalarBits) {
    const TargetGuard guard;
    const std::vector<std::string> targets = simdTargets();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::mt19937 rng(29);
    for (int trial = 0; trial < 100; ++trial) {
        const int n = std::uniform_int_distribution<int>(1, 64)(rng);
        Row accum = randomRow(rng), color = randomRow(rng);
        float revealage[kPixels];
        for (int i = 0; i < kPixels; ++i) {
            accum.a[i] = pick(rng, {0.0f, -0.0f, -1.0f, nan, 1e-30f}, 0.0f, 3000.0f);
            revealage[i] = pick(rng, {0.0f, 1.0f}, 0.0f, 1.0f);
        }
        Row expected = color;
        for (int i = 0; i < n; ++i) {
            const glm::vec4 c = compositing::weightedResolve(
                {accum.r[i], accum.g[i], accum.b[i], accum.a[i]}, revealage[i],
                {color.r[i], color.g[i], color.b[i], color.a[i]});
            expected.r[i] = c.r;
            expected.g[i] = c.g;
            expected.b[i] = c.b;
            expected.a[i] = c.a;
        }
        for (const std::string& target : targets) {
            useSimdTarget(target);
            Row got = color;
            const WboitRowTargets t{nullptr, nullptr,   nullptr, accum.r, accum.g, accum.b,
                                    accum.a, revealage, nullptr, nullptr, nullptr};
            wboitResolveRow(t, got.r, got.g, got.b, got.a, n);
            ASSERT_TRUE(got == expected) << target << " trial " << trial;
        }
    }
}

// The same bits in every lane, but for NaNs, which need only both be NaN: which operand's NaN an
// operation passes on depends on the order the compiler gives the operands of a sum or a product,
// in the scalar code too (oit/framebuffer_rows.h).
bool sameOrNaN(const float (&got)[kPixels], const float (&expected)[kPixels]) {
    for (int i = 0; i < kPixels; ++i)
        if (std::bit_cast<std::uint32_t>(got[i]) != std::bit_cast<std::uint32_t>(expected[i]) &&
            !(std::isnan(got[i]) && std::isnan(expected[i])))
            return false;
    return true;
}

// The triangle's perspective: 1 / w and view depth per vertex, now and then a 0 or an infinity.
SetupTriangle randomPerspective(std::mt19937& rng) {
    const float inf = std::numeric_limits<float>::infinity();
    SetupTriangle t;
    for (int v = 0; v < 3; ++v) {
        t.invW[std::size_t(v)] = pick(rng, {1.0f, 0.0f, inf}, 0.01f, 10.0f);
        t.viewDepth[std::size_t(v)] = pick(rng, {0.0f, 1.0f}, 0.1f, 100.0f);
    }
    return t;
}

// wboitRow against the scalar path per pixel (wboit.cpp's AccumulateSink: the opaque key's
// test, interpolateViewDepth, wboit::weight and weightedAccumulate), and nearestRow against
// NearestTransparentSink's test and write, for every weight, with and without the pre-pass's
// relative depths; opaque keys tie with a third of the fragments, and the accumulations, the
// nearest depths and the colours include zeros, NaN and infinities.
TEST(FramebufferRows, WboitAndNearestRowsGiveTheScalarBits) {
    const TargetGuard guard;
    const std::vector<std::string> targets = simdTargets();
    const float inf = std::numeric_limits<float>::infinity(),
                nan = std::numeric_limits<float>::quiet_NaN();
    std::mt19937 rng(31);
    std::uniform_int_distribution<std::uint32_t> index(0, 3);
    int checked = 0, passedSome = 0, failedSome = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const int first = std::uniform_int_distribution<int>(0, 63)(rng);
        const int n = std::uniform_int_distribution<int>(1, 64 - first)(rng);
        const glm::vec4 source{pick(rng, {0.0f, nan}, 0.0f, 1.0f), pick(rng, {inf}, 0.0f, 1.0f),
                               pick(rng, {0.0f}, 0.0f, 1.0f), pick(rng, {0.0f, 1.0f}, 0.0f, 1.0f)};
        const RowFragments f = randomTriangleRow(rng, n, source);
        const SetupTriangle t = randomPerspective(rng);
        const WboitRowTriangle triangle{{t.invW[0], t.invW[1], t.invW[2]},
                                        {t.viewDepth[0], t.viewDepth[1], t.viewDepth[2]}};
        const Row opaque = [&] {
            Row o = randomRow(rng);
            for (int k = 0; k < n; ++k)
                if (index(rng) == 0) o.keyDepth[first + k] = depthOf(f, k);
            return o;
        }();
        const Row startAccum = randomRow(rng);
        float startRevealage[kPixels], nearWindow[kPixels], nearView[kPixels];
        for (int i = 0; i < kPixels; ++i) {
            startRevealage[i] = pick(rng, {0.0f, 1.0f, nan}, 0.0f, 1.0f);
            nearWindow[i] = pick(rng, {0.0f, 1.0f, inf}, 0.0f, 1.0f);
            nearView[i] = pick(rng, {0.0f, inf}, 0.0f, 50.0f);
        }
        const auto targetsOf = [&](Row& accum, float* revealage, float* window, float* view) {
            return WboitRowTargets{opaque.keyDepth + first,
                                   opaque.keyDraw + first,
                                   opaque.keyPrimitive + first,
                                   accum.r + first,
                                   accum.g + first,
                                   accum.b + first,
                                   accum.a + first,
                                   revealage + first,
                                   accum.count + first,
                                   window + first,
                                   view + first};
        };
        const auto viewDepthOf = [&](int k) {
            return interpolateViewDepth(t, f.plane.l1(f.lo + k), f.plane.l2(f.lo + k));
        };
        for (const std::string_view name : wboit::kWeightNames)
            for (const bool relative : {false, true}) {
                const WboitWeight weight = *wboit::parseWeight(name);
                Row expected = startAccum;
                float expectedRevealage[kPixels];
                std::copy(startRevealage, startRevealage + kPixels, expectedRevealage);
                int expectedPassed = 0;
                for (int k = 0; k < n; ++k) {
                    const int i = first + k;
                    const DepthKey key{depthOf(f, k), f.drawIndex, f.primitiveIndex};
                    if (!precedesWithoutBranches(
                            key, {opaque.keyDepth[i], opaque.keyDraw[i], opaque.keyPrimitive[i]}))
                        continue;
                    ++expectedPassed;
                    const float z = viewDepthOf(k);
                    const float w =
                        wboit::weight(weight, relative ? z - nearView[i] : z,
                                      relative ? key.depth - nearWindow[i] : key.depth, source.a);
                    glm::vec4 accum{expected.r[i], expected.g[i], expected.b[i], expected.a[i]};
                    compositing::weightedAccumulate(accum, expectedRevealage[i], source, w);
                    expected.r[i] = accum.r;
                    expected.g[i] = accum.g;
                    expected.b[i] = accum.b;
                    expected.a[i] = accum.a;
                    ++expected.count[i];
                }
                passedSome += expectedPassed > 0;
                failedSome += expectedPassed < n;
                for (const std::string& target : targets) {
                    useSimdTarget(target);
                    Row got = startAccum;
                    float revealage[kPixels], window[kPixels], view[kPixels];
                    std::copy(startRevealage, startRevealage + kPixels, revealage);
                    std::copy(nearWindow, nearWindow + kPixels, window);
                    std::copy(nearView, nearView + kPixels, view);
                    ASSERT_EQ(wboitRow(targetsOf(got, revealage, window, view), f, triangle, weight,
                                       relative),
                              expectedPassed)
                        << target << " trial " << trial << " " << name;
                    ASSERT_TRUE(sameOrNaN(got.r, expected.r) && sameOrNaN(got.g, expected.g) &&
                                sameOrNaN(got.b, expected.b) && sameOrNaN(got.a, expected.a) &&
                                std::equal(got.count, got.count + kPixels, expected.count))
                        << target << " trial " << trial << " " << name;
                    ASSERT_TRUE(sameOrNaN(revealage, expectedRevealage))
                        << target << " trial " << trial << " " << name;
                    ++checked;
                }
            }
        // The pre-pass: in front of the opaque key and nearer than the nearest so far.
        for (const bool keep : {false, true}) {
            float expectedWindow[kPixels], expectedView[kPixels];
            std::copy(nearWindow, nearWindow + kPixels, expectedWindow);
            std::copy(nearView, nearView + kPixels, expectedView);
            int expectedPassed = 0;
            for (int k = 0; k < n; ++k) {
                const int i = first + k;
                const DepthKey key{depthOf(f, k), f.drawIndex, f.primitiveIndex};
                if (!(precedes(key,
                               {opaque.keyDepth[i], opaque.keyDraw[i], opaque.keyPrimitive[i]}) &&
                      key.depth < expectedWindow[i]))
                    continue;
                ++expectedPassed;
                if (!keep) continue;
                expectedWindow[i] = key.depth;
                expectedView[i] = viewDepthOf(k);
            }
            for (const std::string& target : targets) {
                useSimdTarget(target);
                Row unused = startAccum;
                float revealage[kPixels], window[kPixels], view[kPixels];
                std::copy(nearWindow, nearWindow + kPixels, window);
                std::copy(nearView, nearView + kPixels, view);
                ASSERT_EQ(nearestRow(targetsOf(unused, revealage, window, view), f, triangle, keep),
                          expectedPassed)
                    << target << " trial " << trial;
                ASSERT_TRUE(sameOrNaN(window, expectedWindow)) << target << " trial " << trial;
                ASSERT_TRUE(sameOrNaN(view, expectedView)) << target << " trial " << trial;
                ++checked;
            }
        }
    }
    EXPECT_GT(passedSome, 1000);
    EXPECT_GT(failedSome, 1000);
    EXPECT_EQ(checked, 200 * (16 + 2) * int(targets.size()));
}

// Pinning a target uses it, an unknown name leaves the pin as it was, and "" lets Highway choose
// the best again.
TEST(FramebufferRows, TargetsArePinnedAndUnknownOnesRefused) {
    const TargetGuard guard;
    const std::vector<std::string> targets = simdTargets();
    const std::string best = simdTarget();
    EXPECT_EQ(best, targets.front());
    useSimdTarget(targets.back());
    EXPECT_EQ(simdTarget(), targets.back());
    EXPECT_EQ(simdTargets(), targets) << "the list does not depend on the pin";
    EXPECT_THROW(useSimdTarget("AVX9"), std::invalid_argument);
    EXPECT_EQ(simdTarget(), targets.back());
    useSimdTarget("");
    EXPECT_EQ(simdTarget(), best);
}

bool sameBits(const Image& a, const Image& b) {
    return a.color.size() == b.color.size() &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0 &&
           a.transparentCount == b.transparentCount;
}

TEST(FramebufferRows, ImagesAreThePerFragmentBitsAtEveryTargetAndThreadCount) {
    const TargetGuard guard;
    const std::vector<std::string> targets = simdTargets();
    for (const Scene& scene : test::uniformScenes()) {
        const std::vector<Draw> draws = scene.draws();
        const FrameInput in = frameInput(scene, 0, draws);
        const Scene reference = test::perFragment(scene);
        const std::vector<Draw> referenceDraws = reference.draws();
        const FrameInput referenceIn = frameInput(reference, 0, referenceDraws);
        // Every strategy with a row kernel, WBOIT with each weight and with the pre-pass.
        std::vector<std::pair<std::string, StrategyOptions>> cases;
        for (const char* strategy : {"opaque", "blend-unsorted", "additive", "multiplicative",
                                     "sorted-object-zwrite", "peel"})
            cases.emplace_back(strategy, StrategyOptions{});
        for (const std::string_view weight : wboit::kWeightNames)
            for (const char* strategy : {"wboit", "wboit-prepass"})
                cases.emplace_back(strategy, StrategyOptions{{"wboit-weight", weight}});
        for (const auto& [strategy, options] : cases) {
            const RenderResult expected =
                render(referenceIn, scene.background, strategy,
                       RenderOptions{0, ExecutionMode::TileParallel, options});
            ASSERT_GT(expected.stats.raster.depthPassed, 1000u) << scene.name << " " << strategy;
            // The per-fragment scene's opaque passes test its transparent triangles too (their
            // opacity is not known before shading), so only the stored fragments compare; the
            // tests passed compare between the targets.
            std::uint64_t passed = 0;
            for (const std::string& target : targets) {
                useSimdTarget(target);
                for (const int threads : {0, 2}) {
                    const RenderResult got =
                        render(in, scene.background, strategy,
                               RenderOptions{threads, ExecutionMode::TileParallel, options});
                    EXPECT_TRUE(sameBits(got.image, expected.image))
                        << scene.name << " " << strategy << " " << target << " " << threads;
                    EXPECT_EQ(got.stats.raster.stored, expected.stats.raster.stored);
                    if (passed == 0) passed = got.stats.raster.depthPassed;
                    EXPECT_EQ(got.stats.raster.depthPassed, passed) << target << " " << threads;
                }
            }
        }
    }
}

}  // namespace
}  // namespace oitref
