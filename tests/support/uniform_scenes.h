// Scenes for the tests of the rasterizer's row paths (RowSink, SpanSink): unlit scenes, one
// surface per triangle, with opaque and transparent triangles; and the same scene made to take
// the per-fragment path, the row paths' oracle.
#pragma once

#include "scenes/scene_loader.h"
#include "shading/alpha_program.h"

#include <utility>
#include <vector>

namespace oitref::test {

// A soup with every third material made opaque, and planes all at one depth with every fourth
// opaque, where every depth test is decided by the draw index.
inline std::vector<Scene> uniformScenes() {
    std::vector<Scene> scenes;
    Scene soup = loadScene("soup:count=1500,seed=5,width=160,height=120");
    for (std::size_t i = 0; i < soup.materials.size(); i += 3)
        std::get<UnlitMaterial>(soup.materials[i]).alpha.value = 1.0f;
    scenes.push_back(std::move(soup));
    Scene ties = loadScene("planes:n=12,width=96,height=80");
    for (Mesh& m : ties.meshes)
        for (glm::vec3& p : m.positions) p.z = 0.0f;
    for (std::size_t i = 0; i < ties.materials.size(); i += 4)
        std::get<UnlitMaterial>(ties.materials[i]).alpha.value = 1.0f;
    scenes.push_back(std::move(ties));
    return scenes;
}

// The same scene with every material's alpha a ScreenLens program whose lens covers no pixel
// centre: the same alpha at every fragment, but a program that reads the fragment's pixel, so
// the rasterizer takes the per-fragment path (test() and write() per fragment, no row path).
inline Scene perFragment(Scene scene) {
    for (Material& m : scene.materials) {
        AlphaProgram& alpha = std::get<UnlitMaterial>(m).alpha;
        alpha.kind = AlphaProgram::Kind::ScreenLens;
        alpha.lensRadius = 0.0f;
    }
    return scene;
}

}  // namespace oitref::test
