// The ground truth against the brute-force oracle (oracle.h) on every scene of every adversarial
// family (scene_families.h), from fixed seeds, every pixel compared, edge-ambiguous ones
// included (those where a texture or an alpha test decides within rounding are counted and left
// out, oracle.h): the same surfaces (draw, primitive) at every pixel, each at the oracle's exact
// depth within the float rounding of the depth plane, in an order the exact depths allow,
// composited to the oracle's value within the float rounding of a composite, and the same mask. A
// failing scene is written as a scene file and printed as a one-line reproducer.
#include "tests/reference/oracle_check.h"
#include "tests/reference/scene_families.h"
#include "tests/support/scene_writer.h"

#include "oit/tolerance.h"
#include "reference/reference_renderer.h"
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <unistd.h>

namespace oitref {
namespace {

std::filesystem::path failureDir() {
    if (const char* d = std::getenv("OITREF_FAILURE_DIR")) return d;
    return std::filesystem::temp_directory_path() / "oitref-property-failures";
}

class PropertyFamilies : public testing::TestWithParam<test::SceneFamily> {};

// OITREF_PROPERTY_SEED=S runs one seed of each family (a reproducer's); OITREF_PROPERTY_SCALE=k
// runs k times the CI's count.
TEST_P(PropertyFamilies, ReferenceEqualsTheOracle) {
    const test::SceneFamily& family = GetParam();
    std::uint64_t first = 0, count = std::uint64_t(family.scenes);
    if (const char* s = std::getenv("OITREF_PROPERTY_SEED")) first = std::stoull(s), count = 1;
    if (const char* s = std::getenv("OITREF_PROPERTY_SCALE")) count *= std::stoull(s);
    std::uint64_t pixels = 0, surfaces = 0, ambiguous = 0, deepest = 0, opaqueScenes = 0,
                  textureAmbiguous = 0;
    double worstRelative = 0;
    int failures = 0;
    for (std::uint64_t seed = first; seed < first + count && failures < 3; ++seed) {
        const Scene scene = family.make(seed);
        const std::vector<Draw> draws = scene.draws();
        const FrameInput input = frameInput(scene, 0, draws);
        // Every eighth seed also as the all-opaque ground truth (the `opaque` strategy's).
        const bool allOpaque = seed % 8 == 7;
        ReferenceOptions options;
        options.recordSurfaces = true;
        options.allOpaque = allOpaque;
        const ReferenceResult ref = renderReference(input, scene.background, options);
        const test::OracleResult oracle = test::renderOracle(input, scene.background, allOpaque);
        const test::Shading shading = test::shadingOf(scene);
        pixels += ref.stats.pixels;
        surfaces += ref.stats.surfaces;
        ambiguous += ref.stats.edgeAmbiguousPixels;
        opaqueScenes += allOpaque ? 1 : 0;
        for (const std::uint32_t c : ref.image.transparentCount)
            deepest = std::max<std::uint64_t>(deepest, c);
        for (std::size_t i = 0; i < ref.surfaces.size(); ++i) {
            if (oracle.textureAmbiguous[i]) {
                ++textureAmbiguous;
                continue;
            }
            const std::optional<std::string> what = test::comparePixel(
                ref, oracle, i, glm::dvec4(scene.background), shading, worstRelative);
            if (!what) continue;
            const int x = int(i % std::size_t(scene.camera.width)),
                      y = int(i / std::size_t(scene.camera.width));
            std::filesystem::create_directories(failureDir());
            const std::filesystem::path file =
                failureDir() / (std::string(family.name) + "-" + std::to_string(seed) + ".json");
            const std::string summary = "property test: family " + std::string(family.name) +
                                        ", seed " + std::to_string(seed) + ", pixel " +
                                        std::to_string(x) + "," + std::to_string(y) +
                                        (allOpaque ? ", all surfaces opaque" : "");
            test::writeSceneFile(scene, summary, file);
            ADD_FAILURE() << "REPRODUCE family " << family.name << " seed " << seed << " pixel "
                          << x << "," << y << (allOpaque ? " (all opaque)" : "") << ": " << *what
                          << "; scene written to " << file.string() << "; oitref reference --scene "
                          << file.string() << " --debug-pixel " << x << "," << y
                          << " (or OITREF_PROPERTY_SEED=" << seed
                          << " oitref_tests --gtest_filter='*PropertyFamilies*" << family.name
                          << "*')";
            ++failures;
            break;
        }
    }
    // Left-out pixels must stay rare, or the family would test little.
    EXPECT_LE(textureAmbiguous * 100, std::max<std::uint64_t>(surfaces, 100))
        << "more than 1 % of the surfaces' pixels left out";
    std::cout << "[ measured ] family " << family.name << " (" << family.stresses << "): " << count
              << " scenes from seed " << first << " (" << opaqueScenes << " of them all opaque), "
              << pixels << " pixels, " << surfaces << " surfaces, up to " << deepest << " layers, "
              << ambiguous << " edge-ambiguous pixels, " << textureAmbiguous
              << " left out where a texture or alpha test decides within rounding; largest "
                 "composite error "
              << worstRelative << " of the magnitude\n";
}

INSTANTIATE_TEST_SUITE_P(Families, PropertyFamilies, testing::ValuesIn(test::sceneFamilies()),
                         [](const auto& p) { return std::string(p.param.name); });

// A reproducer reproduces: the scene file written for a failing seed loads into a scene whose
// ground truth is the same bits as the generated scene's.
TEST(PropertyReproducers, SceneFilesReadBackTheSameScene) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("oitref-reproducers-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    for (const test::SceneFamily& family : test::sceneFamilies())
        for (const std::uint64_t seed : {0, 1, 97, 194, 291}) {
            const Scene scene = family.make(seed);
            const std::filesystem::path file =
                dir / (std::string(family.name) + "-" + std::to_string(seed) + ".json");
            test::writeSceneFile(scene, "round trip", file);
            const Scene loaded = loadScene(file.string());
            const std::vector<Draw> a = scene.draws(), b = loaded.draws();
            const ReferenceResult ra =
                renderReference(frameInput(scene, 0, a), scene.background, {});
            const ReferenceResult rb =
                renderReference(frameInput(loaded, 0, b), loaded.background, {});
            EXPECT_EQ(ra.image.color, rb.image.color) << family.name << " seed " << seed;
            EXPECT_EQ(ra.stats.triangles, rb.stats.triangles) << family.name << " seed " << seed;
        }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace oitref
