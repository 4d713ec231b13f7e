// Same scene, strategy and settings give bit-identical images and counters for every thread
// count and on a repeated run (DESIGN.md "Determinism").
#include "oit/registry.h"
#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <cstring>

namespace oitref {
namespace {

bool bitIdentical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(glm::vec4)) == 0 &&
           std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0 &&
           a.transparentCount == b.transparentCount;
}

void expectSameCounters(const RenderStats& a, const RenderStats& b) {
    EXPECT_EQ(a.raster.generated, b.raster.generated);
    EXPECT_EQ(a.raster.depthTested, b.raster.depthTested);
    EXPECT_EQ(a.raster.depthPassed, b.raster.depthPassed);
    EXPECT_EQ(a.raster.discarded, b.raster.discarded);
    EXPECT_EQ(a.raster.stored, b.raster.stored);
    EXPECT_EQ(a.geometry.emitted, b.geometry.emitted);
    EXPECT_EQ(a.geometry.clipped, b.geometry.clipped);
}

class Determinism : public testing::TestWithParam<std::string_view> {};

TEST_P(Determinism, ThreadCountsAndRepeatsGiveIdenticalBits) {
    const Scene scene = loadScene("soup:count=3000,seed=3,width=256,height=192");
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    const RenderResult sync = render(in, scene.background, GetParam(), RenderOptions{0});
    ASSERT_GT(sync.stats.raster.generated, 10000u) << "the scene should exercise the strategy";
    for (const int threads : {1, 2, 2}) {
        const RenderResult r = render(in, scene.background, GetParam(), RenderOptions{threads});
        EXPECT_TRUE(bitIdentical(sync.image, r.image)) << threads << " threads";
        expectSameCounters(sync.stats, r.stats);
    }
}

std::vector<std::string_view> allStrategies() {
    std::vector<std::string_view> ids;
    for (const StrategyEntry& e : strategyRegistry()) ids.push_back(e.id);
    return ids;
}

INSTANTIATE_TEST_SUITE_P(AllStrategies, Determinism, testing::ValuesIn(allStrategies()),
                         [](const auto& p) {
                             std::string name(p.param);
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

}  // namespace
}  // namespace oitref
