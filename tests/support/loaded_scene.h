// A scene loaded by spec for a test, optionally shrunk to at most maxSide pixels a side, with
// its draws kept alive for the frame inputs that refer to them.
#pragma once

#include "scenes/scene_loader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace oitref::test {

struct LoadedScene {
    Scene scene;
    std::vector<Draw> draws;

    explicit LoadedScene(const std::string& spec, int maxSide = 0) : scene(loadScene(spec)) {
        if (maxSide > 0)
            scene.setResolution(std::min(scene.camera.width, maxSide),
                                std::min(scene.camera.height, maxSide));
        draws = scene.draws();
    }
    FrameInput input() const { return frameInput(scene, 0, draws); }
};

// A scene spec as a GoogleTest parameter name: every character but letters and digits becomes
// '_' ("engine:material=lens" -> "engine_material_lens").
inline std::string testNameOf(std::string spec) {
    for (char& c : spec)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return spec;
}

// The parameter-name generator of a suite whose parameter is a scene spec.
struct SceneSpecName {
    template <class P> std::string operator()(const testing::TestParamInfo<P>& p) const {
        return testNameOf(std::string(p.param));
    }
};

}  // namespace oitref::test
