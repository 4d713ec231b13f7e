// A scene loaded by spec for a test, optionally shrunk to at most maxSide pixels a side, with
// its draws kept alive for the frame inputs that refer to them.
#pragma once

#include "scenes/scene_loader.h"

#include <algorithm>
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

}  // namespace oitref::test
