// The ground truth against closed forms and against the rasterizer.
#include "reference/reference_renderer.h"

#include "oit/renderer.h"
#include "scenes/scene_loader.h"

#include "tests/support/loaded_scene.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace oitref {
namespace {

using Loaded = test::LoadedScene;

glm::dvec4 closedFormPlanes(int n, double alpha) {
    glm::dvec4 acc(0.0);
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 c((37 * i % 101) / 100.0, (53 * i % 101) / 100.0, (71 * i % 101) / 100.0);
        acc += (1.0 - acc.a) * glm::dvec4(c * alpha, alpha);
    }
    return acc;
}

TEST(Reference, PlanesMatchClosedFormWithExactlyNSurfacesPerPixel) {
    for (const int n : {1, 7, 64, 200})
        for (const double alpha : {0.05, 0.5}) {
            const std::string spec = "planes:n=" + std::to_string(n) +
                                     ",alpha=" + std::to_string(alpha) + ",width=40,height=24";
            const Loaded l(spec);
            const ReferenceResult r = renderReference(l.input(), l.scene.background, {});
            const glm::dvec4 exact = closedFormPlanes(n, alpha);
            double worst = 0;
            for (const glm::vec4& c : r.image.color)
                for (int k = 0; k < 4; ++k)
                    worst = std::max(worst, std::abs(double(c[k]) - exact[k]));
            EXPECT_LE(worst, 1e-7) << spec;
            for (const std::uint32_t count : r.image.transparentCount)
                ASSERT_EQ(count, std::uint32_t(n)) << spec << ": every surface once";
            EXPECT_EQ(r.stats.surfaces, std::uint64_t(n) * 40 * 24) << spec;
        }
}

// Five stacked planes, each a grid of triangles whose edges and vertices lie on pixel
// centres: the covers of both triangles of every edge contain those centres (and several at
// vertices), and only the fill-rule ownership keeps each surface once.
TEST(Reference, SharedEdgesThroughPixelCentresCountEachSurfaceOnce) {
    Scene scene;
    scene.camera.explicitMatrices = true;  // identity: positions are NDC
    scene.camera.width = scene.camera.height = 32;
    UnlitMaterial m;
    m.alpha.value = 0.5f;
    m.cull = CullMode::None;
    scene.materials.push_back(m);
    const int cells = 9;  // 4-pixel cells from -1.5 to 34.5 px; vertices on pixel centres
    for (int layer = 0; layer < 5; ++layer) {
        Mesh& mesh = scene.meshes.emplace_back();
        const float z = -0.5f + 0.2f * float(layer);
        for (int j = 0; j <= cells; ++j)
            for (int i = 0; i <= cells; ++i) {
                const float px = 0.5f + 4.0f * float(i) - 2.0f, py = 0.5f + 4.0f * float(j) - 2.0f;
                mesh.positions.push_back({px / 16.0f - 1.0f, 1.0f - py / 16.0f, z});
            }
        for (std::uint32_t j = 0; j < cells; ++j)
            for (std::uint32_t i = 0; i < cells; ++i) {
                const std::uint32_t a = j * (cells + 1) + i, b = a + 1, c = a + cells + 1,
                                    d = c + 1;
                mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
            }
        scene.objects.push_back(
            {"layer", std::size_t(layer), 0, glm::mat4(1.0f), std::uint32_t(layer)});
    }
    const std::vector<Draw> draws = scene.draws();
    const ReferenceResult r = renderReference(frameInput(scene, 0, draws), glm::vec4(0.0f), {});
    EXPECT_GT(r.stats.notOwned, 0u) << "the test must put samples on shared edges";
    // The grid covers every pixel centre of the 32x32 image.
    int wrong = 0;
    for (std::size_t i = 0; i < r.image.transparentCount.size(); ++i)
        if (r.image.transparentCount[i] != 5 && ++wrong <= 5)
            ADD_FAILURE() << "pixel " << i % 32 << "," << i / 32 << " counts "
                          << r.image.transparentCount[i];
    EXPECT_EQ(wrong, 0) << "pixels that do not count 5 surfaces";
    std::cout << "[ measured ] shared-edge grid: " << r.stats.candidates << " candidates, "
              << r.stats.notOwned << " not owned, " << r.stats.edgeAmbiguousPixels
              << " edge-ambiguous pixels\n";
}

class ReferenceVsOpaque : public testing::TestWithParam<const char*> {};

// The opaque rasterizer and the all-opaque reference see the same nearest surface on every
// pixel, edge-ambiguous ones included: both apply the same fill rule to the same triangles.
TEST_P(ReferenceVsOpaque, AgreeOnEveryPixel) {
    const Loaded l(GetParam(), 160);
    ReferenceOptions o;
    o.allOpaque = true;
    const ReferenceResult ref = renderReference(l.input(), l.scene.background, o);
    const RenderResult ras = render(l.input(), l.scene.background, "opaque", {0});
    int differ = 0;
    for (std::size_t i = 0; i < ref.image.color.size(); ++i) {
        const glm::vec4 d = glm::abs(ref.image.color[i] - ras.image.color[i]);
        if (std::max({d.r, d.g, d.b, d.a}) > 1e-5f && ++differ <= 3)
            ADD_FAILURE() << GetParam() << ": pixel " << i % 160 << "," << i / 160 << " differs"
                          << (ref.edgeAmbiguous[i] ? " (edge-ambiguous)" : "");
    }
    EXPECT_EQ(differ, 0) << GetParam();
    EXPECT_EQ(ref.stats.owned, ref.stats.surfaces + ref.stats.discarded) << "no duplicates";
    std::cout << "[ measured ] " << GetParam() << ": " << ref.stats.edgeAmbiguousPixels
              << " edge-ambiguous pixels of " << ref.image.color.size() << ", "
              << ref.stats.candidates << " candidates, " << ref.stats.owned << " owned\n";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, ReferenceVsOpaque,
                         testing::Values("planes", "soup", "cyclic-triangles", "intersecting",
                                         "three-objects", "three-objects:two_sided=true",
                                         "half-moon", "wide", "deep", "deep-occluded",
                                         "hairball:count=400", "engine", "three-meshes-pan"),
                         test::SceneSpecName());

TEST(Reference, MatchesBlendUnsortedOnPlanesBackToFront) {
    const Loaded l("planes:n=32,alpha=0.3,order=b2f,width=64,height=48");
    const ReferenceResult ref = renderReference(l.input(), l.scene.background, {});
    const RenderResult ras = render(l.input(), l.scene.background, "blend-unsorted", {2});
    for (std::size_t i = 0; i < ref.image.color.size(); ++i)
        for (int k = 0; k < 4; ++k)
            ASSERT_NEAR(ref.image.color[i][k], ras.image.color[i][k], 1e-5f) << i;
}

// Screen-parallel triangles at distinct depths, drawn far to near: back to front at every
// pixel, so blend-unsorted is exact by construction and must equal the reference.
TEST(Reference, MatchesBlendUnsortedOnADepthSortedSoup) {
    Scene scene;
    scene.camera.explicitMatrices = true;  // identity: positions are NDC
    scene.camera.width = 96;
    scene.camera.height = 80;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1.2f, 1.2f), c(0.0f, 1.0f), a(0.1f, 0.9f);
    const int count = 300;
    for (int i = 0; i < count; ++i) {
        const float z = 0.9f - 1.8f * float(i) / count;  // far to near in draw order
        Mesh& m = scene.meshes.emplace_back();
        m.positions = {{u(rng), u(rng), z}, {u(rng), u(rng), z}, {u(rng), u(rng), z}};
        m.indices = {0, 1, 2};
        UnlitMaterial mat;
        mat.cull = CullMode::None;
        mat.color = {c(rng), c(rng), c(rng)};
        mat.alpha.value = a(rng);
        scene.materials.push_back(mat);
        scene.objects.push_back(
            {"t", std::size_t(i), std::uint32_t(i), glm::mat4(1.0f), std::uint32_t(i)});
    }
    const std::vector<Draw> draws = scene.draws();
    const FrameInput in = frameInput(scene, 0, draws);
    const ReferenceResult ref = renderReference(in, glm::vec4(0.0f), {});
    const RenderResult ras = render(in, glm::vec4(0.0f), "blend-unsorted", {2});
    ASSERT_GT(ref.stats.surfaces, 100000u) << "many layers per pixel";
    double worst = 0;
    for (std::size_t i = 0; i < ref.image.color.size(); ++i)
        for (int k = 0; k < 4; ++k)
            worst =
                std::max(worst, double(std::abs(ref.image.color[i][k] - ras.image.color[i][k])));
    EXPECT_LE(worst, 1e-5);
    EXPECT_EQ(ref.image.transparentCount, ras.image.transparentCount);
}

TEST(Reference, DebugPixelRecordsEveryCandidateAndItsFate) {
    // The centre of (5, 10) lies on the diagonal x + y = 16 px shared by each quad's two
    // triangles.
    const Loaded l("planes:n=3,width=16,height=16");
    ReferenceOptions o;
    o.debugPixel = glm::ivec2(5, 10);
    const ReferenceResult r = renderReference(l.input(), l.scene.background, o);
    int owned = 0, notOwned = 0;
    for (const DebugCandidate& c : r.debugCandidates) {
        owned += c.fate == DebugCandidate::Fate::Owned;
        if (c.fate == DebugCandidate::Fate::NotOwned) {
            ++notOwned;
            // The centre lies on the diagonal: an edge value of 0 on an edge that is not top
            // or left (bias -1) is what rejects it.
            bool onEdge = false;
            for (std::size_t k = 0; k < 3; ++k) onEdge |= c.edge[k] == 0 && c.bias[k] == -1;
            EXPECT_TRUE(onEdge) << "triangle " << c.triangle;
        }
    }
    EXPECT_EQ(owned, 3) << "one owner per quad";
    EXPECT_EQ(notOwned, 3) << "the other triangle of each quad";
    const ReferenceResult none = renderReference(l.input(), l.scene.background, {});
    EXPECT_TRUE(none.debugCandidates.empty());
}

TEST(Reference, IsBitIdenticalForEveryThreadCount) {
    const Loaded l("three-objects", 128);
    const ReferenceResult a =
        renderReference(l.input(), l.scene.background, {0, false, std::nullopt});
    for (const int threads : {1, 2}) {
        const ReferenceResult b =
            renderReference(l.input(), l.scene.background, {threads, false, std::nullopt});
        EXPECT_EQ(0, std::memcmp(a.image.color.data(), b.image.color.data(),
                                 a.image.color.size() * sizeof(glm::vec4)));
        EXPECT_EQ(a.image.transparentCount, b.image.transparentCount);
        EXPECT_EQ(a.edgeAmbiguous, b.edgeAmbiguous);
        EXPECT_EQ(a.stats.candidates, b.stats.candidates);
        EXPECT_EQ(a.magnitude, b.magnitude);
    }
}

}  // namespace
}  // namespace oitref
