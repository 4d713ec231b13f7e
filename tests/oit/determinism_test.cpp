// Same scene, strategy and settings give bit-identical images and counters for every thread
// count and on a repeated run (docs/pipeline.md "Determinism").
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

// Every field of a counter struct (raster/counters.h).
template <class C> void expectSameFields(const C& a, const C& b) {
    for (const CounterField<C>& f : C::fields())
        EXPECT_EQ(a.*f.member, b.*f.member) << (f.name ? f.name : "(internal)");
}

void expectSameCounters(const RenderStats& a, const RenderStats& b) {
    expectSameFields(a.raster, b.raster);
    expectSameFields(a.geometry, b.geometry);
    // The strategy's own counters too, except timings and the pool pages touched, which in the
    // tile-parallel mode are the tiles in flight and so grow with the thread count.
    ASSERT_EQ(a.report.counters.size(), b.report.counters.size());
    for (std::size_t i = 0; i < a.report.counters.size(); ++i) {
        const std::string& name = a.report.counters[i].first;
        if (name.ends_with("_ms") || name == "pool_bytes_claimed") continue;
        EXPECT_EQ(a.report.counters[i].second, b.report.counters[i].second) << name;
    }
}

class Determinism : public testing::TestWithParam<std::string_view> {};

// An unlit random soup; lit two-sided meshes with an opaque one behind; a hairball whose
// camera sits inside it, so that the near plane clips; textured and alpha-tested cards, whose
// quads and samples must not depend on the tiling either.
const char* const kScenes[] = {"soup:count=3000,seed=3,width=256,height=192",
                               "three-objects:two_sided=true", "hairball:count=300,eye=[0,0,0.3]",
                               "foliage"};

TEST_P(Determinism, ThreadCountsAndRepeatsGiveIdenticalBits) {
    std::uint64_t clipped = 0;
    for (const char* spec : kScenes) {
        Scene scene = loadScene(spec);
        scene.setResolution(std::min(scene.camera.width, 256), std::min(scene.camera.height, 192));
        const std::vector<Draw> draws = scene.draws();
        const FrameInput in = frameInput(scene, 0, draws);
        const RenderResult sync = render(in, scene.background, GetParam(), RenderOptions{0});
        ASSERT_GT(sync.stats.raster.generated, 10000u) << spec << " should exercise the strategy";
        clipped += sync.stats.geometry.clipped;
        for (const int threads : {1, 2, 2, 64}) {
            const RenderResult r = render(in, scene.background, GetParam(), RenderOptions{threads});
            EXPECT_TRUE(bitIdentical(sync.image, r.image)) << spec << ", " << threads << " threads";
            expectSameCounters(sync.stats, r.stats);
        }
    }
    EXPECT_GT(clipped, 0u) << "some scene should exercise the clipper";
}

std::vector<std::string_view> allStrategies() {
    std::vector<std::string_view> ids;
    for (const StrategyEntry& e : strategyRegistry()) ids.push_back(e.id);
    return ids;
}

INSTANTIATE_TEST_SUITE_P(AllStrategies, Determinism, testing::ValuesIn(allStrategies()),
                         [](const auto& p) {
                             std::string name(p.param);
                             std::string out;
                             for (const char c : name)
                                 out += c == '-' ? "_" : c == '*' ? "_star" : std::string(1, c);
                             return out;
                         });

}  // namespace
}  // namespace oitref
