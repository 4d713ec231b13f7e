// The planes scene's closed form (docs/scene-format.md "Built-in scenes", planes), written from the
// text independently of the generator: quad i's colour and depth, and renders of the scene for the
// strategy tests.
#pragma once

#include "oit/renderer.h"
#include "scenes/scene_loader.h"
#include "tests/support/image_compare.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace oitref::test {

// Quad i's straight colour and alpha.
inline glm::dvec4 planeColor(int i, double alpha) {
    return {(37 * i % 101) / 100.0, (53 * i % 101) / 100.0, (71 * i % 101) / 100.0, alpha};
}

// Quad i's NDC depth (quad 0 is the nearest).
inline double planeNdcDepth(int i, int n) {
    return -0.9 + 1.8 * (i + 0.5) / n;
}

// The front-to-back over of the `layers` nearest quads (all of them by default).
inline glm::dvec4 closedFormOver(int n, double alpha, int layers = -1) {
    glm::dvec4 acc(0.0);
    for (int i = 0; i < (layers < 0 ? n : std::min(n, layers)); ++i) {
        const glm::dvec4 c = planeColor(i, alpha);
        acc += (1.0 - acc.a) * glm::dvec4(glm::dvec3(c) * alpha, alpha);
    }
    return acc;
}

inline RenderResult renderPlanes(const std::string& params, const std::string& strategy,
                                 glm::vec4 background = glm::vec4(0.0f),
                                 const StrategyOptions& options = {}) {
    Scene scene = loadScene("planes:" + params);
    scene.background = background;
    const std::vector<Draw> draws = scene.draws();
    return render(frameInput(scene, 0, draws), scene.background, strategy,
                  RenderOptions{2, ExecutionMode::TileParallel, options});
}

inline void expectWithin(const Image& image, const glm::dvec4& expected, double tolerance,
                         const std::string& what = "") {
    const ImageDiff d = compareImage(image, [&](int, int) { return expected; });
    EXPECT_LE(d.maxAbs, tolerance) << what << " " << d;
}

inline double maxErrorTo(const Image& image, const glm::dvec4& expected) {
    return compareImage(image, [&](int, int) { return expected; }).maxAbs;
}

}  // namespace oitref::test
