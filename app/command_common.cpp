// The preparation every rendering command shares (command_common.h): loading, resolution, frame
// ranges and their validation, strategy selection, staged output and file stems.
#include "command_common.h"

#include "printf.h"

#include "oit/registry.h"
#include "oit/renderer.h"
#include "raster/limits.h"
#include "scenes/scene_loader.h"

#include <algorithm>
#include <ostream>

namespace oitref {

Scene loadCommandScene(const std::string& spec, std::ostream& warnings, std::string_view prefix) {
    Scene scene = loadScene(spec);
    for (const std::string& w : scene.warnings) warnings << prefix << w << "\n";
    return scene;
}

PreparedScene::PreparedScene(Scene loaded, const std::string& spec, const FrameRequest& r)
    : scene(std::move(loaded)) {
    applyResolution(r.width, r.height, scene);
    const int frames = scene.frameCount();
    if (r.firstFlag && (r.first < 0 || r.first >= frames))
        throw InputError(strprintf("%s %d is outside 0..%d (the scene's frames)", r.firstFlag,
                                   r.first, frames - 1));
    const int available = frames - r.first;
    if (r.count && (*r.count < 1 || *r.count > available))
        throw InputError(r.first == 0
                             ? strprintf("--frames %d is outside 1..%d (the scene's frames)",
                                         *r.count, available)
                             : strprintf("--frames %d is outside 1..%d (the scene's frames from "
                                         "%d)",
                                         *r.count, available, r.first));
    first = r.first;
    end = first + r.count.value_or(r.allFrames ? available : 1);
    draws = scene.draws();
    for (int f = first; f < end; ++f) try {
            validateFrameInput(input(f));
        } catch (const std::invalid_argument& e) {
            throw InputError(spec + ": " + e.what());
        }
}

std::vector<std::string> selectStrategies(const std::string& spec) {
    std::vector<std::string> ids;
    if (spec == "all") {
        for (const StrategyEntry& e : strategyRegistry()) ids.emplace_back(e.id);
        return ids;
    }
    for (std::size_t start = 0;;) {
        const std::size_t comma = spec.find(',', start);
        const std::string id = spec.substr(start, comma - start);
        if (!findStrategy(id))
            throw InputError("unknown strategy '" + id + "' (see `oitref list`)");
        if (std::find(ids.begin(), ids.end(), id) != ids.end())
            throw InputError("strategy '" + id + "' is given twice");
        ids.push_back(id);
        if (comma == std::string::npos) return ids;
        start = comma + 1;
    }
}

void applyResolution(const std::optional<int>& width, const std::optional<int>& height,
                     Scene& scene) {
    const auto check = [](const char* what, int v) {
        if (v < 1 || v > limits::kMaxViewport)
            throw InputError(strprintf("--%s %d is outside 1..%d", what, v, limits::kMaxViewport));
    };
    if (width) check("width", *width);
    if (height) check("height", *height);
    scene.setResolution(width.value_or(scene.camera.width), height.value_or(scene.camera.height));
}

void checkStrategies(Renderer& renderer, const std::vector<std::string>& ids, const Scene& scene) {
    for (const std::string& id : ids) try {
            renderer.check(id, scene.camera.width, scene.camera.height);
        } catch (const std::invalid_argument& e) {
            throw InputError(id + ": " + e.what());
        }
}

void openStagedOutput(std::optional<StagedOutput>& staged, const std::filesystem::path& out) {
    try {
        staged.emplace(out);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--out: ") + e.what());
    }
}

std::string frameFileStem(const std::string& strategy, int frame, int sceneFrames) {
    const std::string name = strategyFileStem(strategy);
    if (sceneFrames == 1) return name;
    const int digits = std::max(4, int(std::to_string(sceneFrames - 1).size()));
    return strprintf("%s.%0*d", name.c_str(), digits, frame);
}

}  // namespace oitref
