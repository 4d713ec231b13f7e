// The pixel probe lists a pixel's fragments and composites them exactly.
#include "oit/pixel_probe.h"
#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

namespace oitref {
namespace {

TEST(PixelProbe, PlanesListsEveryQuadAndItsExactComposite) {
    const Scene scene = loadScene("planes:n=6,alpha=0.4,order=f2b,width=40,height=30");
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    const PixelProbe p = probePixel(in, scene.background, 13, 17);
    ASSERT_EQ(p.fragments.size(), 6u);
    for (std::size_t i = 0; i + 1 < p.fragments.size(); ++i)
        EXPECT_LT(p.fragments[i].key.depth, p.fragments[i + 1].key.depth) << "f2b: nearest first";
    EXPECT_EQ(p.transparentInFront, 6);
    EXPECT_GT(p.nearestOpaque.depth, 1.0f) << "no opaque surface";
    ASSERT_EQ(p.steps.size(), 7u) << "six fragments, then the background";
    EXPECT_EQ(p.steps.front().fragment, 0) << "f2b: the first drawn is the nearest";
    EXPECT_EQ(p.steps.back().fragment, -1);
    EXPECT_EQ(p.steps.back().accumulated, p.exact);
    EXPECT_FLOAT_EQ(p.steps.front().accumulated.a, 0.4f);
    // The same pixel of the b2f render, which is exact, matches the probe's composite.
    const Scene b2f = loadScene("planes:n=6,alpha=0.4,order=b2f,width=40,height=30");
    const std::vector<Draw> d2 = b2f.draws();
    const RenderResult r = render(frameInput(b2f, 0, d2), b2f.background, "blend-unsorted", {0});
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(r.image.at(13, 17)[k], p.exact[k], 1e-6f) << k;
}

TEST(PixelProbe, StopsAtTheNearestOpaqueSurface) {
    Scene scene = loadScene("three-objects");
    scene.setResolution(64, 64);
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    const RenderResult r = render(in, scene.background, "blend-unsorted", {0});
    // Find a pixel where the opaque back bunny is seen through the others; its depth AOV is
    // the nearest opaque surface. Each probe sets up the whole frame, so search a small block.
    for (int y = 24; y < 40; ++y)
        for (int x = 32; x < 48; ++x) {
            if (r.image.transparentCount[r.image.index(x, y)] == 0 ||
                r.image.depth[r.image.index(x, y)] >= 1.0f)
                continue;
            const PixelProbe p = probePixel(in, scene.background, x, y);
            if (p.nearestOpaque.depth > 1.0f || p.transparentInFront == 0) continue;
            EXPECT_FLOAT_EQ(p.exact.a, 1.0f);
            EXPECT_EQ(p.nearestOpaque.drawIndex, 2u) << "the yellow bunny, drawn last";
            EXPECT_FLOAT_EQ(r.image.depth[r.image.index(x, y)], p.nearestOpaque.depth);
            return;
        }
    FAIL() << "no pixel shows the opaque bunny behind a transparent object";
}

TEST(PixelProbe, OutsideTheViewportIsAnError) {
    const Scene scene = loadScene("planes:width=8,height=8");
    const std::vector<Draw> draws = scene.draws();
    EXPECT_THROW(probePixel(frameInput(scene, 0, draws), scene.background, 8, 0),
                 std::invalid_argument);
}

}  // namespace
}  // namespace oitref
