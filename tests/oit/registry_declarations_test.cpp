// What each registry row declares its strategy asks of the renderer (oit/registry.h: drawOrder,
// contended, lightGrid, deep) is what the strategy does, for every row without a line per row: a
// row that claims a contended mode or a deep capture its class lacks fails here, and so does one
// that leaves out its family's (the rows that declare each are counted), or a sorting row's
// order. The light grid only saves work: lighting from it gives the bits lighting with every
// light gives (ABufferResolve.LitVectorsGiveTheWalksBitsCountersAndDeepCaptures), so a wrong
// declaration costs time, not pixels; what is checked is that the renderer builds it exactly for
// the rows that declare it.
#include "oit/registry.h"
#include "oit/renderer.h"
#include "scenes/scene_loader.h"
#include "tests/support/planes.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace oitref {
namespace {

using test::closedFormOver;
using test::maxErrorTo;

struct LoadedFrame {
    explicit LoadedFrame(const char* spec) : scene(loadScene(spec)), draws(scene.draws()) {}
    FrameInput input() const { return frameInput(scene, 0, draws); }
    Scene scene;
    std::vector<Draw> draws;
};

// A contended-mode render succeeds exactly for the rows that declare it, and then gives the
// tile-parallel image's coverage; the others refuse with std::invalid_argument (not the base
// class's std::logic_error, which a row claiming a mode its class lacks would reach).
TEST(RegistryDeclarations, ContendedModeIsWhatTheRowSays) {
    const LoadedFrame f("planes:n=4,width=16,height=16");
    RenderOptions contended{0, ExecutionMode::Contended};
    contended.contendedThreads = 2;
    int declared = 0;
    for (const StrategyEntry& e : strategyRegistry()) {
        if (!e.contended) {
            EXPECT_THROW(render(f.input(), f.scene.background, e.id, contended),
                         std::invalid_argument)
                << e.id;
            continue;
        }
        ++declared;
        const RenderResult c = render(f.input(), f.scene.background, e.id, contended);
        const RenderResult t = render(f.input(), f.scene.background, e.id, RenderOptions{0});
        EXPECT_EQ(c.image.transparentCount, t.image.transparentCount) << e.id;
    }
    EXPECT_EQ(declared, 9);  // the A-buffer family: ppll-*, presort-*
}

// A deep capture fills a list per pixel for the rows that declare it (four planes cover every
// pixel: four surfaces each), and is refused for the others.
TEST(RegistryDeclarations, DeepCaptureIsWhatTheRowSays) {
    const LoadedFrame f("planes:n=4,width=16,height=16");
    int declared = 0;
    for (const StrategyEntry& e : strategyRegistry()) {
        Renderer renderer(RenderOptions{0});
        Image image;
        DeepFrame deep;
        if (!e.deep) {
            EXPECT_THROW(renderer.render(f.input(), f.scene.background, e.id, image, &deep),
                         std::invalid_argument)
                << e.id;
            continue;
        }
        ++declared;
        renderer.render(f.input(), f.scene.background, e.id, image, &deep);
        ASSERT_EQ(deep.pixels.size(), 16u * 16u) << e.id;
        for (const std::vector<DeepFragment>& pixel : deep.pixels)
            EXPECT_EQ(pixel.size(), 4u) << e.id;
    }
    EXPECT_EQ(declared, 9);  // the A-buffer family: the strategies that keep per-pixel lists
}

// The light grid is built for the rows that declare they light from it, and only for them.
TEST(RegistryDeclarations, TheLightGridIsBuiltForTheRowsThatUseIt) {
    Scene scene = loadScene("many-lights");
    scene.setResolution(64, 48);
    const std::vector<Draw> draws = scene.draws();
    ASSERT_GT(scene.lights.localCount(), 0u);
    RenderOptions options{0};
    options.lightGrid.culling = LightCulling::Raster;
    int declared = 0;
    for (const StrategyEntry& e : strategyRegistry()) {
        const RenderResult r = render(frameInput(scene, 0, draws), scene.background, e.id, options);
        EXPECT_EQ(r.stats.lightGrid.culling != LightCulling::None, e.lightGrid) << e.id;
        declared += e.lightGrid ? 1 : 0;
    }
    EXPECT_EQ(declared, 9);  // the A-buffer family, which lights at resolve
}

// The draw order a row declares is the one the pipeline sorts into: planes submitted front to
// back, which over blending in submission order gets wrong, come out exact (within float
// rounding) for every row that sorts back to front, and far from it for blend-unsorted.
TEST(RegistryDeclarations, TheDeclaredDrawOrderIsTheOneDrawn) {
    const glm::dvec4 exact = closedFormOver(8, 0.5);
    int sorting = 0;
    for (const StrategyEntry& e : strategyRegistry()) {
        if (e.drawOrder == DrawOrder::Submission) continue;
        ++sorting;
        const RenderResult r = test::renderPlanes("n=8,alpha=0.5,order=f2b", std::string(e.id));
        EXPECT_LE(maxErrorTo(r.image, exact), 1e-5) << e.id;
    }
    EXPECT_EQ(sorting, 3);  // sorted-object, sorted-object-zwrite, sorted-triangle
    const RenderResult unsorted = test::renderPlanes("n=8,alpha=0.5,order=f2b", "blend-unsorted");
    EXPECT_GT(maxErrorTo(unsorted.image, exact), 0.1);
}

}  // namespace
}  // namespace oitref
