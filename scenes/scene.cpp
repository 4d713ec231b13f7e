#include "scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace oitref {

View Scene::view(int frame) const {
    View v;
    v.width = camera.width;
    v.height = camera.height;
    if (camera.explicitMatrices && cameraPath.empty()) {
        v.viewFromWorld = camera.viewFromWorld;
        v.clipFromView = camera.clipFromView;
        return v;
    }
    const CameraPose& pose = cameraPath.empty() ? camera.pose : cameraPath.at(std::size_t(frame));
    v.viewFromWorld = glm::lookAt(pose.eye, pose.target, pose.up);
    v.clipFromView = camera.explicitMatrices
                         ? camera.clipFromView
                         : glm::perspective(glm::radians(camera.fovYDegrees),
                                            float(camera.width) / float(camera.height),
                                            camera.nearPlane, camera.farPlane);
    return v;
}

void Scene::setResolution(int width, int height) {
    const glm::vec2 scale(float(width) / float(camera.width), float(height) / float(camera.height));
    for (Material& m : materials)
        std::visit(
            [&](MaterialBase& b) {
                if (b.alpha.kind != AlphaProgram::Kind::ScreenLens &&
                    b.alpha.kind != AlphaProgram::Kind::LensDepthFade)
                    return;
                b.alpha.lensCenter *= scale;
                b.alpha.lensRadius *= scale.y;
                if (b.alpha.kind == AlphaProgram::Kind::ScreenLens) b.alpha.lensFeather *= scale.y;
            },
            m);
    camera.width = width;
    camera.height = height;
}

std::vector<Draw> Scene::draws() const {
    std::vector<Draw> d;
    d.reserve(objects.size());
    for (const SceneObject& o : objects)
        d.push_back({&meshes.at(o.mesh), o.worldFromObject, o.material, o.objectId});
    return d;
}

FrameInput frameInput(const Scene& scene, int frame, const std::vector<Draw>& draws) {
    FrameInput in;
    in.view = scene.view(frame);
    in.draws = draws;
    in.materials = scene.materials;
    in.lights = &scene.lights;
    return in;
}

}  // namespace oitref
