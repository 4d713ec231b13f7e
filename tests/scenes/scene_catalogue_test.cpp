// The scene files of scenes/: each loads with its expected objects; their parameters, camera path,
// colours and framing; the lens kept in place by setResolution.
#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>

namespace oitref {
namespace {

bool isTransparent(const Material& m) {
    return opacityOf(base(m)) != Opacity::AlwaysOpaque;
}

std::size_t countTransparent(const Scene& s) {
    std::size_t n = 0;
    for (const SceneObject& o : s.objects) n += isTransparent(s.materials.at(o.material));
    return n;
}

struct CatalogueEntry {
    const char* spec;
    std::size_t objects;
    std::size_t transparentObjects;
};

class SceneCatalogue : public ::testing::TestWithParam<CatalogueEntry> {};

TEST_P(SceneCatalogue, LoadsWithExpectedObjects) {
    const CatalogueEntry& e = GetParam();
    const Scene s = loadScene(e.spec);
    EXPECT_EQ(s.objects.size(), e.objects) << e.spec;
    EXPECT_EQ(countTransparent(s), e.transparentObjects) << e.spec;
    EXPECT_FALSE(s.summary.empty());
    for (const SceneObject& o : s.objects) {
        ASSERT_LT(o.mesh, s.meshes.size());
        ASSERT_LT(o.material, s.materials.size());
        EXPECT_GT(s.meshes[o.mesh].triangleCount(), 0u) << o.name;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, SceneCatalogue,
    ::testing::Values(
        CatalogueEntry{"cyclic-triangles", 4, 4}, CatalogueEntry{"intersecting", 2, 2},
        CatalogueEntry{"three-objects", 3, 2}, CatalogueEntry{"three-objects:alpha=0.3", 3, 2},
        CatalogueEntry{"three-objects:two_sided=true", 3, 2},
        CatalogueEntry{"three-objects:teapot_material=checker", 3, 2},
        CatalogueEntry{"half-moon", 2, 2}, CatalogueEntry{"wide", 10, 10},
        CatalogueEntry{"deep", 10, 10}, CatalogueEntry{"deep-occluded", 11, 10},
        CatalogueEntry{"hairball:count=50", 1, 1}, CatalogueEntry{"engine", 1, 1},
        CatalogueEntry{"engine:material=opaque", 1, 0},
        CatalogueEntry{"engine:material=lens", 1, 1}, CatalogueEntry{"three-meshes-pan", 3, 3},
        CatalogueEntry{"engine:material=pbr-glass", 1, 1},
        CatalogueEntry{"engine:material=pbr-lens", 1, 1},
        CatalogueEntry{"engine:material=pbr-parts", 1, 1},
        CatalogueEntry{"engine:material=pbr-opaque", 1, 0}, CatalogueEntry{"atrium", 33, 16},
        CatalogueEntry{"particles-textured", 13, 13}, CatalogueEntry{"foliage", 21, 20}),
    [](const ::testing::TestParamInfo<CatalogueEntry>& p) {
        std::string name = p.param.spec;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    });

const Material& materialOf(const Scene& s, const std::string& name) {
    for (const SceneObject& o : s.objects)
        if (o.name == name) return s.materials.at(o.material);
    throw std::runtime_error("no object " + name);
}

TEST(Scene, SetResolutionKeepsTheLensInPlace) {
    Scene s = loadScene("engine:material=lens");
    const AlphaProgram before = base(s.materials.at(s.objects.at(0).material)).alpha;
    ASSERT_EQ(before.kind, AlphaProgram::Kind::ScreenLens);
    const glm::vec2 size(float(s.camera.width), float(s.camera.height));
    s.setResolution(s.camera.width / 2, s.camera.height * 2);
    const AlphaProgram after = base(s.materials.at(s.objects.at(0).material)).alpha;
    EXPECT_EQ(after.lensCenter / glm::vec2(float(s.camera.width), float(s.camera.height)),
              before.lensCenter / size);
    EXPECT_FLOAT_EQ(after.lensRadius, before.lensRadius * 2.0f);
}

TEST(SceneCatalogue, ThreeMeshesPanStepsFiveDegreesForTenFrames) {
    const Scene s = loadScene("three-meshes-pan");
    ASSERT_EQ(s.frameCount(), 10);
    const auto angle = [&](int f) {
        const glm::vec3 d = s.cameraPath[std::size_t(f)].eye - s.cameraPath[std::size_t(f)].target;
        return std::atan2(d.x, d.z);
    };
    for (int f = 1; f < 10; ++f)
        EXPECT_NEAR(std::abs(angle(f) - angle(f - 1)), glm::radians(5.0f), 1e-5f) << "frame " << f;
}

TEST(SceneCatalogue, ThreeObjectsParametersReachMaterials) {
    const Scene def = loadScene("three-objects");
    const Scene low = loadScene("three-objects:alpha=0.3,two_sided=true");
    const char* front = "front (dragon stand-in)";
    EXPECT_EQ(base(materialOf(def, front)).alpha.value, 0.5f);
    EXPECT_EQ(base(materialOf(def, front)).cull, CullMode::Back);
    EXPECT_EQ(base(materialOf(low, front)).alpha.value, 0.3f);
    EXPECT_EQ(base(materialOf(low, front)).cull, CullMode::None);
    EXPECT_EQ(base(materialOf(low, "back bunny")).alpha.value, 1.0f);
    EXPECT_EQ(std::get<LambertMaterial>(materialOf(def, "front (dragon stand-in)")).color,
              glm::vec3(0, 1, 1));
    EXPECT_EQ(std::get<LambertMaterial>(materialOf(def, "middle teapot")).color,
              glm::vec3(1, 0, 1));
    EXPECT_EQ(std::get<LambertMaterial>(materialOf(def, "back bunny")).color, glm::vec3(1, 1, 0));
    // The two bunnies share one mesh.
    EXPECT_EQ(def.meshes.size(), 2u);
}

TEST(SceneCatalogue, DeepGoesFromCyanToMagentaInStepsOfATenth) {
    const Scene s = loadScene("deep");
    ASSERT_EQ(s.objects.size(), 10u);
    const View v = s.view(0);
    float previousDepth = 0.0f;
    for (std::size_t i = 0; i < 10; ++i) {
        const glm::vec3 c = std::get<LambertMaterial>(s.materials.at(s.objects[i].material)).color;
        EXPECT_NEAR(c.r, 0.1f * float(i), 1e-6f) << i;
        EXPECT_NEAR(c.g, 1.0f - 0.1f * float(i), 1e-6f) << i;
        EXPECT_EQ(c.b, 1.0f);
        EXPECT_EQ(base(s.materials.at(s.objects[i].material)).alpha.value, 0.5f);
        // Each copy is farther from the camera than the one before.
        const float depth = -(v.viewFromWorld * s.objects[i].worldFromObject[3]).z;
        if (i > 0) {
            EXPECT_GT(depth, previousDepth) << i;
        }
        previousDepth = depth;
    }
}

TEST(SceneCatalogue, HalfMoonSphereCentreIsBehindArcBoxCentre) {
    const Scene s = loadScene("half-moon");
    const View v = s.view(0);
    auto boxCentreDepth = [&](const SceneObject& o) {
        glm::vec3 lo(1e30f), hi(-1e30f);
        for (const glm::vec3& p : s.meshes.at(o.mesh).positions) {
            const glm::vec3 w = glm::vec3(o.worldFromObject * glm::vec4(p, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
        return -(v.viewFromWorld * glm::vec4(0.5f * (lo + hi), 1.0f)).z;
    };
    EXPECT_GT(boxCentreDepth(s.objects[1]), boxCentreDepth(s.objects[0]));
}

TEST(SceneCatalogue, EngineIsFramedByTheCamera) {
    const Scene s = loadScene("engine");
    const View v = s.view(0);
    const SceneObject& o = s.objects.at(0);
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& p : s.meshes.at(o.mesh).positions) {
        const glm::vec4 c = v.clipFromWorld() * o.worldFromObject * glm::vec4(p, 1.0f);
        ASSERT_GT(c.w, 0.0f);
        lo = glm::min(lo, glm::vec2(c) / c.w);
        hi = glm::max(hi, glm::vec2(c) / c.w);
    }
    // Inside the viewport and filling a good part of it.
    EXPECT_GT(lo.x, -1.0f);
    EXPECT_GT(lo.y, -1.0f);
    EXPECT_LT(hi.x, 1.0f);
    EXPECT_LT(hi.y, 1.0f);
    EXPECT_GT(hi.x - lo.x, 1.0f);
}

}  // namespace
}  // namespace oitref
