// Reading a scene file's camera and camera path from JSON (camera_reader.h).
#include "camera_reader.h"

#include "raster/limits.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <optional>
#include <string>

namespace oitref {

namespace {

constexpr int kMaxFrames = 100'000;

// eye, target and up over `pose`; refuses a pose that does not define a view.
CameraPose readPose(JsonReader& r, CameraPose pose) {
    pose.eye = r.vec<3>("eye", pose.eye);
    pose.target = r.vec<3>("target", pose.target);
    pose.up = r.vec<3>("up", pose.up);
    if (const std::optional<std::string> problem = poseProblem(pose)) r.fail(*problem);
    return pose;
}

}  // namespace

bool readCamera(JsonReader& r, Camera& c) {
    const std::optional<JsonReader> view = r.find("view_from_world");
    const std::optional<JsonReader> clip = r.find("clip_from_view");
    if (view && (r.has("eye") || r.has("target") || r.has("up")))
        r.fail("give eye/target/up or view_from_world, not both");
    if (clip && (r.has("fov_y_deg") || r.has("near") || r.has("far")))
        r.fail("give fov_y_deg/near/far or clip_from_view, not both");
    c.pose = readPose(r, c.pose);
    if (const std::optional<JsonReader> fov = r.find("fov_y_deg")) {
        c.fovYDegrees = fov->number();
        if (!(c.fovYDegrees > 0.0f && c.fovYDegrees < 180.0f))
            fov->fail("expected a field of view in (0, 180) degrees");
    }
    c.nearPlane = r.positive("near", c.nearPlane);
    c.farPlane = r.positive("far", c.farPlane);
    if (c.nearPlane >= c.farPlane)
        r.fail("near (" + std::to_string(c.nearPlane) + ") must be less than far (" +
               std::to_string(c.farPlane) + ")");
    c.width = r.integer("width", c.width, 1, limits::kMaxViewport);
    c.height = r.integer("height", c.height, 1, limits::kMaxViewport);
    r.finish();
    // Scene::view uses both matrices once either is explicit, so the other is computed here.
    c.explicitMatrices = view || clip;
    c.viewFromWorld = view ? view->matrix() : glm::lookAt(c.pose.eye, c.pose.target, c.pose.up);
    c.clipFromView =
        clip ? clip->matrix()
             : glm::perspective(glm::radians(c.fovYDegrees), float(c.width) / float(c.height),
                                c.nearPlane, c.farPlane);
    return view.has_value();
}

void readCameraPath(JsonReader& r, const Camera& camera, bool viewGiven,
                    std::vector<CameraPose>& poses) {
    if (viewGiven) r.fail("a camera path needs a look-at camera, not view_from_world");
    if (r.isArray()) {
        for (std::size_t i = 0; i < r.size(); ++i) {
            JsonReader pose = r.element(i);
            poses.push_back(readPose(pose, camera.pose));
            pose.finish();
        }
        if (poses.empty()) r.fail("the camera path is empty");
        return;
    }
    JsonReader pan = r.at("pan");
    r.finish();
    // The eye circles the target about +y, starting by default where the camera is.
    const CameraPose& start = camera.pose;
    const glm::vec3 target = pan.vec<3>("target", start.target);
    const glm::vec3 offset = start.eye - target;
    const float radius = pan.positive("radius", glm::length(glm::vec2(offset.x, offset.z)));
    const float height = pan.number("height", offset.y);
    const float from = pan.number("from_deg", glm::degrees(std::atan2(offset.x, offset.z)));
    const float step = pan.number("step_deg", 5.0f);
    const int frames = pan.at("frames").integer(1, kMaxFrames);
    pan.finish();
    for (int k = 0; k < frames; ++k) {
        const float theta = glm::radians(from + step * float(k));
        CameraPose pose = start;
        pose.target = target;
        pose.eye = target + glm::vec3(radius * std::sin(theta), height, radius * std::cos(theta));
        poses.push_back(pose);
    }
}

}  // namespace oitref
