// Every strategy that guarantees an exact result against the ground truth on the textured
// family's scenes (scene_families.h): the rasterizer's side of what the property test checks of
// the reference. Its fragments take the texels of every texture role from both coordinate sets
// in 2x2 quads, through every sink, and the reference takes the same ones, so each exact
// strategy passes `oitref validate`'s verdict on every scene.
#include "tests/reference/scene_families.h"

#include "app/verdict.h"
#include "oit/abuffer_strategy.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {
namespace {

const test::SceneFamily& texturedFamily() {
    for (const test::SceneFamily& f : test::sceneFamilies())
        if (std::string_view(f.name) == "textured") return f;
    throw std::logic_error("no textured family");
}

// The A-buffer strategies' pool sized for the family's viewports of a few pixels: 4 MiB, not
// the default's 4 tiles of 256 layers. Pages cost nothing until touched in a Release build, but
// AddressSanitizer poisons the whole allocation on every render, which took this test from 4 s
// to 18 minutes there. An overflow would be a warning, which the test refuses.
StrategyOptions optionsFor(const StrategyEntry& e) {
    if (std::find(e.options.begin(), e.options.end(), &kABufferMbOption) == e.options.end())
        return {};
    return StrategyOptions{{kABufferMbOption.name, "4"}};
}

TEST(TexturedFamily, ExactStrategiesPassTheVerdict) {
    int scenes = 0, runs = 0;
    for (std::uint64_t seed = 0; seed < std::uint64_t(texturedFamily().scenes); ++seed) {
        const Scene scene = texturedFamily().make(seed);
        const std::vector<Draw> draws = scene.draws();
        const FrameInput input = frameInput(scene, 0, draws);
        const ReferenceResult truth = renderReference(input, scene.background, {1, false, {}});
        const ReferenceResult opaqueTruth = renderReference(input, scene.background, {1, true, {}});
        ++scenes;
        for (const StrategyEntry& e : strategyRegistry()) {
            const StrategyOptions options = optionsFor(e);
            const Guarantee g = guaranteeOf(e, options);
            if (g.kind != ToleranceClass::Exact) continue;
            const RenderResult r = render(input, scene.background, std::string(e.id),
                                          {2, ExecutionMode::TileParallel, options});
            const Verdict v = judge(r.image, e.ignoresAlpha ? opaqueTruth : truth, g, {});
            ++runs;
            EXPECT_TRUE(r.stats.report.warnings.empty())
                << "seed " << seed << " " << e.id << ": " << r.stats.report.warnings.front();
            EXPECT_TRUE(v.pass) << "seed " << seed << " " << e.id << ": " << v.overBound
                                << " pixels over their bound, worst " << v.worstX << "," << v.worstY
                                << " at " << v.worstRatio << " times it";
        }
    }
    std::cout << "[ measured ] textured family: " << scenes << " scenes, " << runs
              << " exact strategy runs judged\n";
}

}  // namespace
}  // namespace oitref
