// What the commands that render a scene share: the scene loaded and prepared for the frames a
// command works on (every input check before any output), the strategies it names, its staged
// output folder, and the names of its files.
#pragma once

#include "exit_status.h"
#include "staged_output.h"

#include "scenes/scene.h"

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

class Renderer;

// Loads the scene `spec` names (scenes/scene_loader.h) and prints what loading left out, one
// line per warning after `prefix`, on `warnings`.
Scene loadCommandScene(const std::string& spec, std::ostream& warnings, std::string_view prefix);

// The resolution and the frames a command asks of a scene, as its options name them.
struct FrameRequest {
    std::optional<int> width, height;  // --width, --height over the scene's resolution
    int first = 0;                     // the first frame, checked when firstFlag names it
    const char* firstFlag = nullptr;   // the option naming it (--frame, --first-frame), if any
    std::optional<int> count;          // --frames
    bool allFrames = false;            // without --frames: every frame from the first, not one
};

// A scene ready for a command: the resolution applied, the frames checked against the scene's,
// its draws built and every frame's input validated, so that bad input is refused (InputError)
// before anything is written. Neither copied nor moved: the draws point into the scene's meshes.
class PreparedScene {
public:
    // `spec` names the scene in the messages.
    PreparedScene(Scene scene, const std::string& spec, const FrameRequest& request);
    PreparedScene(const PreparedScene&) = delete;
    PreparedScene& operator=(const PreparedScene&) = delete;

    FrameInput input(int frame) const { return frameInput(scene, frame, draws); }

    Scene scene;
    std::vector<Draw> draws;
    int first = 0, end = 1;  // the frames [first, end)
};

// The strategy ids of `spec`: "all" or a comma-separated list, in its order; unknown or repeated
// ids are refused.
std::vector<std::string> selectStrategies(const std::string& spec);

// --width/--height applied to a loaded scene, checked against the limits.
void applyResolution(const std::optional<int>& width, const std::optional<int>& height,
                     Scene& scene);

// Every selected strategy's options checked against the scene's resolution before the first
// render.
void checkStrategies(Renderer& renderer, const std::vector<std::string>& ids, const Scene& scene);

// The command's --out folder, staged (staged_output.h): refused as bad input before anything
// is written when it cannot be one.
void openStagedOutput(std::optional<StagedOutput>& staged, const std::filesystem::path& out);

// The stem of a frame's files: STRATEGY (the registry's file stem) for a scene without a camera
// path, else STRATEGY.FRAME, the frame number padded to the digits of the scene's frame count
// (at least 4), so that names sort.
std::string frameFileStem(const std::string& strategy, int frame, int sceneFrames);

}  // namespace oitref
