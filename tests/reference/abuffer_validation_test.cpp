// The A-buffer family against the ground truth: every exact variant equals the reference (to
// 1e-5, off edge-ambiguous pixels) on the catalogue scenes, and the early-termination variants
// stay within the bound their saturation threshold implies (oit/README.md "Early termination").
#include "oit/renderer.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include "tests/support/loaded_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <string>

namespace oitref {
namespace {

using Loaded = test::LoadedScene;

struct Error {
    double maxAbs = 0;  // over pixels that are not edge-ambiguous
    int ambiguousOver = 0;
};

Error compare(const Image& image, const ReferenceResult& truth, double tolerance) {
    Error e;
    for (std::size_t i = 0; i < image.color.size(); ++i) {
        const glm::vec4 d = glm::abs(image.color[i] - truth.image.color[i]);
        const double m = std::max({d.r, d.g, d.b, d.a});
        if (truth.edgeAmbiguous[i])
            e.ambiguousOver += m > tolerance ? 1 : 0;
        else
            e.maxAbs = std::max(e.maxAbs, m);
    }
    return e;
}

const char* const kScenes[] = {"planes",
                               "planes:order=f2b,alpha=0.3",
                               "soup",
                               "cyclic-triangles",
                               "intersecting",
                               "three-objects",
                               "three-objects:two_sided=true",
                               "half-moon",
                               "wide",
                               "deep",
                               "deep-occluded",
                               "hairball:count=400",
                               "engine",
                               "engine:material=lens",
                               "three-meshes-pan"};

const char* const kExact[] = {"ppll-postsort",     "ppll-postmerge16", "presort-lf",
                              "presort-lf-merge2", "presort-lf-bp",    "presort-cs"};

std::string testName(std::string name) {
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

class ABufferVsReference : public testing::TestWithParam<const char*> {};

TEST_P(ABufferVsReference, ExactVariantsMatchTheGroundTruth) {
    const Loaded l(GetParam(), 128);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    Renderer renderer(RenderOptions{2});
    Image image;
    std::uint32_t deepest = 0;
    for (const std::uint32_t c : truth.image.transparentCount) deepest = std::max(deepest, c);
    for (const char* id : kExact) {
        const RenderStats stats = renderer.render(l.input(), l.scene.background, id, image);
        const Error e = compare(image, truth, 1e-5);
        if (std::string(id) == "ppll-postsort" && deepest > 64) {
            // Beyond its array the post-sort variant is wrong by design: checked elsewhere.
            EXPECT_FALSE(stats.report.warnings.empty()) << GetParam();
            continue;
        }
        EXPECT_LE(e.maxAbs, 1e-5) << GetParam() << ", " << id;
        EXPECT_TRUE(stats.report.warnings.empty()) << GetParam() << ", " << id;
        std::cout << "[ measured ] " << GetParam() << " " << id << ": max abs " << e.maxAbs
                  << ", edge-ambiguous pixels over 1e-5: " << e.ambiguousOver << "\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Catalogue, ABufferVsReference, testing::ValuesIn(kScenes),
                         [](const auto& p) { return testName(p.param); });

// Early termination drops only what lies behind a saturated front: the resolve meets every
// fragment in front of the point where the accumulated opacity reaches the threshold t, so
// the two images differ only in what is composited behind it, weighted by a transmittance of
// at most 1 - t. Both tails are premultiplied colours in [0, C], with C the largest colour
// channel of any surface or the background (1 for these unlit scenes): |error| <= (1 - t) C.
class EarlyTermination : public testing::TestWithParam<const char*> {};

TEST_P(EarlyTermination, StaysWithinTheSaturationBound) {
    const Loaded l(GetParam(), 96);
    const ReferenceResult truth = renderReference(l.input(), l.scene.background, {});
    for (const float saturation : {0.9f, 0.98f}) {
        StrategyOptions options;
        options.abuffer.saturation = saturation;
        Renderer renderer(RenderOptions{2, ExecutionMode::TileParallel, options});
        Image image;
        for (const char* id : {"presort-lf*", "presort-lf-merge2*", "presort-cs*"}) {
            const RenderStats stats = renderer.render(l.input(), l.scene.background, id, image);
            const Error e = compare(image, truth, 1e-5);
            EXPECT_EQ(stats.report.counter("dropped_overflow"), 0.0) << GetParam() << ", " << id;
            // The float composite against the double one adds its rounding.
            EXPECT_LE(e.maxAbs, (1.0 - saturation) + 1e-5) << GetParam() << ", " << id;
            std::cout << "[ measured ] " << GetParam() << " " << id << " at " << saturation
                      << ": max abs " << e.maxAbs << " (bound " << 1.0 - saturation << "), "
                      << stats.report.counter("rejected_saturation")
                      << " fragments rejected by saturation\n";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(UnlitScenes, EarlyTermination,
                         testing::Values("planes:n=40,alpha=0.5,order=f2b",
                                         "planes:n=40,alpha=0.8,order=b2f",
                                         "planes:n=200,alpha=0.05,order=f2b",
                                         "soup:count=2000,alpha_min=0.3,alpha_max=0.9",
                                         "cyclic-triangles"),
                         [](const auto& p) { return testName(p.param); });

}  // namespace
}  // namespace oitref
