// A scene file's `camera` and `camera_path` (docs/scene-format.md "Camera"): a look-at camera
// or explicit matrices, and the poses of an animation, read from JSON with the key at fault
// named.
#pragma once

#include "json_reader.h"
#include "scene.h"

#include <vector>

namespace oitref {

// Reads `r` into `camera`; true when the view matrix was given (view_from_world).
bool readCamera(JsonReader& r, Camera& camera);

// Appends the poses of `camera_path` (a list of poses, or a `pan` about the target) to
// `poses`; a path needs a look-at camera, so it is refused when `viewGiven`.
void readCameraPath(JsonReader& r, const Camera& camera, bool viewGiven,
                    std::vector<CameraPose>& poses);

}  // namespace oitref
