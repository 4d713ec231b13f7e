// The small-triangle workload of the raster benchmarks: a 1024x1024 grid of 4x4-pixel cells,
// each split in two triangles of 8 pixels (131072 triangles), unlit white with alpha 0.5, in
// NDC (identity camera). bench/peers/llvmpipe/gl_workloads.cpp draws the same grid.
#pragma once

#include "scenes/scene.h"

namespace oitref::bench {

inline Scene smallTriangleScene() {
    constexpr int kSize = 1024, kCell = 4, kCells = kSize / kCell;
    Scene s;
    s.name = "grid-small";
    s.camera.explicitMatrices = true;  // identity: positions are NDC
    s.camera.width = s.camera.height = kSize;
    Mesh& m = s.meshes.emplace_back();
    for (int j = 0; j <= kCells; ++j)
        for (int i = 0; i <= kCells; ++i)
            m.positions.push_back(
                {2.0f * float(i) / kCells - 1.0f, 2.0f * float(j) / kCells - 1.0f, 0.0f});
    for (std::uint32_t j = 0; j < kCells; ++j)
        for (std::uint32_t i = 0; i < kCells; ++i) {
            const std::uint32_t a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 1, d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    UnlitMaterial mat;
    mat.alpha.value = 0.5f;
    s.materials.push_back(mat);
    s.objects.push_back({"grid", 0, 0, glm::mat4(1.0f), 0});
    return s;
}

}  // namespace oitref::bench
