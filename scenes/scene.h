// A scene as loaded from a file or built in: camera (and an optional camera path), meshes,
// materials, objects, lights, background. Turns into the pipeline's FrameInput per frame.
#pragma once

#include "scene_error.h"

#include "raster/mesh.h"
#include "raster/pipeline.h"

#include "shading/lights.h"
#include "shading/material.h"

#include <glm/glm.hpp>

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace oitref {

struct CameraPose {
    glm::vec3 eye{0.0f, 0.0f, 3.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
};

struct Camera {
    // Look-at with a symmetric perspective projection, unless explicit matrices are given.
    CameraPose pose;
    float fovYDegrees = 45.0f;
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
    bool explicitMatrices = false;
    glm::mat4 viewFromWorld{1.0f};
    glm::mat4 clipFromView{1.0f};
    int width = 1024;
    int height = 1024;
};

struct SceneObject {
    std::string name;
    std::size_t mesh = 0;  // index into Scene::meshes
    std::uint32_t material = 0;
    glm::mat4 worldFromObject{1.0f};
    std::uint32_t objectId = 0;
};

struct Scene {
    std::string name;     // e.g. "planes" or the file's stem
    std::string source;   // the file path or the built-in spec it came from
    std::string summary;  // one line: what it tests, and what its stand-in meshes stand for
    Camera camera;
    std::vector<CameraPose> cameraPath;  // one pose per frame; empty = the camera's own pose
    std::deque<Mesh> meshes;             // deque: Draw keeps pointers into it while it grows
    std::vector<Material> materials;
    std::vector<SceneObject> objects;
    LightSet lights;
    glm::vec4 background{0.0f};  // premultiplied linear RGBA
    // What loading left out that the file had (a glTF's textures, skins, ...): one line each,
    // printed by the commands.
    std::vector<std::string> warnings;

    // Changes the framebuffer size. Screen-space parameters given in the scene's pixels (the
    // lens of AlphaProgram::Kind::ScreenLens) scale with it, so the lens keeps its place and
    // its size relative to the image height.
    void setResolution(int width, int height);

    int frameCount() const { return cameraPath.empty() ? 1 : int(cameraPath.size()); }
    View view(int frame) const;
    std::vector<Draw> draws() const;
};

// The FrameInput of one frame; `draws` must outlive the result (it is a view).
FrameInput frameInput(const Scene& scene, int frame, const std::vector<Draw>& draws);

// What is wrong with a look-at pose, if anything: not finite, its eye at its target or farther
// from it than float reaches, or its up zero or parallel to the view.
std::optional<std::string> poseProblem(const CameraPose& pose);

// Throws SceneError naming the camera, pose or object when the scene cannot be seen as given:
// a look-at pose that is not finite, whose eye is its target or whose up is parallel to the view;
// view or projection matrices (of any frame) that are not finite or are singular; an object
// transform that is not finite, is singular (a zero scale: the object would draw nothing), or
// takes the mesh's positions beyond float range. `where` names the scene in the message.
// loadScene calls it; scenes built in code may.
void checkSceneGeometry(const Scene& scene, const std::string& where);

// Throws SceneError naming the material when its radiance under the scene's lights could reach
// beyond limits::kMaxRadiance (shading's radianceBound), so that no scene shades an infinity.
// loadScene calls it.
void checkSceneRadiance(const Scene& scene, const std::string& where);

}  // namespace oitref
