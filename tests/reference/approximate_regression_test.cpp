// Measured errors of the approximate strategies against the ground truth, kept as regression
// bounds (the "per-scene regression thresholds"): mean absolute RGBA error at 256x256,
// measured on 2026-12-12. A change of more than 5 % either way means the strategy, the
// reference or the scene changed; update the table only when that change is intended.
#include "app/compare_command.h"
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

namespace oitref {
namespace {

struct Measured {
    const char* scene;
    const char* strategy;
    double meanAbs;
};

const Measured kMeasured[] = {
    {"three-objects", "blend-unsorted", 1.371e-02},
    {"three-objects", "additive", 6.296e-02},
    {"three-objects", "multiplicative", 6.190e-02},
    {"cyclic-triangles", "blend-unsorted", 6.456e-04},
    {"cyclic-triangles", "additive", 9.239e-02},
    {"intersecting", "blend-unsorted", 9.789e-03},
    {"deep", "blend-unsorted", 2.945e-02},
    {"deep", "multiplicative", 6.774e-02},
};

class ApproximateError : public testing::TestWithParam<Measured> {};

TEST_P(ApproximateError, StaysAtItsMeasuredValue) {
    const Measured& m = GetParam();
    Scene scene = loadScene(m.scene);
    scene.setResolution(256, 256);
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    const ReferenceResult ref = renderReference(in, scene.background, {1, false, std::nullopt});
    const RenderResult r = render(in, scene.background, m.strategy, {1});
    const ImageComparison c = compareImages(r.image, ref.image, 1e-5);
    EXPECT_NEAR(c.meanAbs, m.meanAbs, 0.05 * m.meanAbs) << m.scene << " " << m.strategy;
    std::cout << "[ measured ] " << m.scene << " " << m.strategy << ": mean abs " << c.meanAbs
              << ", max abs " << c.maxAbs << ", PSNR " << c.psnr << " dB\n";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, ApproximateError, testing::ValuesIn(kMeasured),
                         [](const testing::TestParamInfo<Measured>& p) {
                             std::string name = std::string(p.param.scene) + "_" + p.param.strategy;
                             for (char& ch : name)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return name;
                         });

}  // namespace
}  // namespace oitref
