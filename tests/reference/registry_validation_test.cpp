// Every registered strategy against the ground truth on the catalogue scenes, judged by the
// class its registry row declares (oit/registry.h): exact, exact within K layers and bounded
// strategies must pass `oitref validate`'s verdict; an approximate strategy (and an
// exact-within-K one on pixels deeper than K) must stay at the errors recorded for it in
// recorded_errors.h. A new strategy is validated here without a test of its own: if it is
// approximate, the failure prints the row to record. The recorded rows with options also run
// their strategy with those options.
#include "recorded_errors.h"

#include "app/image_comparison.h"
#include "app/verdict.h"
#include "oit/registry.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include "tests/support/loaded_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace oitref {
namespace {

constexpr int kSide = 128;

// The scenes: the catalogue, variants that stress one stage (material, lights, two-sided
// surfaces, textures and alpha testing, a camera inside the atrium), and the planes in both
// orders.
const char* const kScenes[] = {"planes",
                               "planes:order=f2b",
                               "planes:order=f2b,alpha=0.3",
                               "soup",
                               "cyclic-triangles",
                               "intersecting",
                               "three-objects",
                               "three-objects:two_sided=true",
                               "three-objects:teapot_material=checker",
                               "half-moon",
                               "three-meshes-pan",
                               "wide",
                               "deep",
                               "deep-occluded",
                               "particles",
                               "particles:smoke_z=-1",
                               "particles-approach",
                               "particles-textured",
                               "foliage",
                               "engine",
                               "engine:material=lens",
                               "engine:material=pbr-lens",
                               "engine:material=pbr-parts",
                               "atrium",
                               "atrium:eye=[3.2,3.5,2],target=[-4,1.5,-4]",
                               "many-lights",
                               "hairball"};

// "name=value name=value" -> the options.
StrategyOptions parseOptions(const std::string& text) {
    StrategyOptions o;
    std::istringstream words(text);
    for (std::string word; words >> word;) {
        const std::size_t eq = word.find('=');
        o.set(word.substr(0, eq), word.substr(eq + 1));
    }
    return o;
}

const RecordedError* findRecorded(const std::string& scene, std::string_view id,
                                  const std::string& options) {
    for (const RecordedError& r : kRecordedErrors)
        if (r.scene == scene && r.strategy == id && r.options == options) return &r;
    return nullptr;
}

class RegistryValidation : public testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        scene_ = loadScene(GetParam());
        scene_.setResolution(kSide, kSide);
        draws_ = scene_.draws();
        truth_ = renderReference(input(), scene_.background, {2, false, std::nullopt});
        opaqueTruth_ = renderReference(input(), scene_.background, {2, true, std::nullopt});
    }
    FrameInput input() const { return frameInput(scene_, 0, draws_); }

    void validate(const StrategyEntry& e, const std::string& optionText) {
        const StrategyOptions options = parseOptions(optionText);
        const RenderResult r = render(input(), scene_.background, std::string(e.id),
                                      {2, ExecutionMode::TileParallel, options});
        const ReferenceResult& truth = e.ignoresAlpha ? opaqueTruth_ : truth_;
        const Guarantee g = guaranteeOf(e, options);
        const Verdict v = judge(r.image, truth, g, {});
        const ImageComparison c = compareImages(r.image, truth.image, 1e-5);
        const std::string what = std::string(GetParam()) + " " + std::string(e.id) +
                                 (optionText.empty() ? "" : " " + optionText);
        EXPECT_TRUE(v.pass) << what << " (" << guaranteeName(g) << "): " << v.overBound
                            << " pixels over their bound, worst " << v.worstX << "," << v.worstY
                            << " at " << v.worstRatio << " times it";
        if (g.kind == ToleranceClass::Exact) {
            EXPECT_TRUE(r.stats.report.warnings.empty())
                << what << ": " << r.stats.report.warnings.front();
        }
        std::cout << "[ measured ] " << what << " (" << guaranteeName(g) << "): mean abs "
                  << c.meanAbs << ", RMSE " << c.rmse << ", PSNR " << c.psnr << " dB, max abs "
                  << c.maxAbs << ", " << 100.0 * c.shareOver8Bit << " % over 1/255\n";
        // A recorded row is checked whatever the class; an approximate result must have one.
        const RecordedError* rec = findRecorded(GetParam(), e.id, optionText);
        const bool approximate = g.kind == ToleranceClass::Approximate ||
                                 (g.kind == ToleranceClass::ExactWithinLayers && v.beyond > 0);
        if (!approximate && !rec) return;
        char row[256];
        std::snprintf(row, sizeof row, "{\"%s\", \"%s\", \"%s\", %.3e, %.3e, %.4g},", GetParam(),
                      std::string(e.id).c_str(), optionText.c_str(), c.meanAbs, c.rmse,
                      100.0 * c.shareOver8Bit);
        if (!rec) {
            ADD_FAILURE() << what << " is approximate here and has no recorded errors; "
                          << "measured, to add to tests/reference/recorded_errors.h:\n    " << row;
            return;
        }
        // Figures are printed to 4 significant digits: 5 % is far above that rounding. Figures
        // at float-rounding level get an absolute floor of 1e-7, and the share one pixel, so
        // that they do not follow the last bit of the compiler.
        const double pixel = 100.0 / double(kSide * kSide);
        EXPECT_NEAR(c.meanAbs, rec->meanAbs, std::max(0.05 * rec->meanAbs, 1e-7)) << what << row;
        EXPECT_NEAR(c.rmse, rec->rmse, std::max(0.05 * rec->rmse, 1e-7)) << what << row;
        EXPECT_NEAR(100.0 * c.shareOver8Bit, rec->percentOver8Bit,
                    std::max(0.05 * rec->percentOver8Bit, pixel))
            << what << row;
    }

    Scene scene_;
    std::vector<Draw> draws_;
    ReferenceResult truth_, opaqueTruth_;
};

TEST_P(RegistryValidation, EveryStrategyKeepsItsClass) {
    for (const StrategyEntry& e : strategyRegistry()) validate(e, "");
    for (const RecordedError& r : kRecordedErrors)
        if (r.scene == std::string_view(GetParam()) && r.options[0] != '\0')
            validate(*findStrategy(r.strategy), r.options);
}

// Every recorded row names a registered strategy and a scene of the list (a stale row fails).
TEST(RegistryValidation, EveryRecordedRowIsRun) {
    for (const RecordedError& r : kRecordedErrors) {
        EXPECT_NE(findStrategy(r.strategy), nullptr) << r.strategy;
        EXPECT_NE(std::find_if(std::begin(kScenes), std::end(kScenes),
                               [&](const char* s) { return r.scene == std::string_view(s); }),
                  std::end(kScenes))
            << r.scene;
        EXPECT_NO_THROW(parseOptions(r.options)) << r.options;
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, RegistryValidation, testing::ValuesIn(kScenes),
                         test::SceneSpecName());

}  // namespace
}  // namespace oitref
