// A scene's per-frame views and draws, setResolution's lens rescaling, the camera and transform
// checks of checkSceneGeometry, and frameInput (scene.h).
#include "scene.h"

#include "raster/limits.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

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

namespace {

template <int N> bool finite(const glm::vec<N, float>& v) {
    for (int i = 0; i < N; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        if (!finite(m[c])) return false;
    return true;
}

void checkPose(const CameraPose& p, const std::string& what) {
    if (const std::optional<std::string> problem = poseProblem(p))
        throw SceneError(what + ": " + *problem);
}

}  // namespace

std::optional<std::string> poseProblem(const CameraPose& p) {
    if (!finite(p.eye) || !finite(p.target) || !finite(p.up))
        return "eye, target and up must be finite";
    // In double: in float, the length of a difference or of a cross product of two far points
    // overflows, and an infinity compared with an infinity would call any up parallel.
    const glm::dvec3 view = glm::dvec3(p.target) - glm::dvec3(p.eye), up(p.up);
    const double distance = glm::length(view);
    if (distance == 0.0) return "eye and target are the same point";
    if (!(distance <= double(std::numeric_limits<float>::max())))
        return "the eye and the target must differ by a finite distance (in float)";
    if (!(glm::length(glm::cross(view / distance, up / glm::length(up))) > 1e-6))
        return "up is parallel to the view direction (or zero)";
    return std::nullopt;
}

void checkSceneGeometry(const Scene& scene, const std::string& where) {
    const Camera& c = scene.camera;
    if (!c.explicitMatrices || !scene.cameraPath.empty()) {
        if (scene.cameraPath.empty()) checkPose(c.pose, where + ": camera");
        for (std::size_t f = 0; f < scene.cameraPath.size(); ++f)
            checkPose(scene.cameraPath[f], where + ": camera_path[" + std::to_string(f) + "]");
    }
    for (int f = 0; f < scene.frameCount(); ++f) {
        const View v = scene.view(f);
        const std::string what =
            where + (scene.cameraPath.empty() ? ": camera" : ": frame " + std::to_string(f));
        if (!finite(v.viewFromWorld))
            throw SceneError(what + ": view_from_world is not finite (eye, target or up too "
                                    "large?)");
        if (!finite(v.clipFromView))
            throw SceneError(what + ": clip_from_view is not finite (fov_y_deg, near or far "
                                    "too small or too large?)");
        const glm::mat4 clipFromWorld = v.clipFromWorld();
        const double det = glm::determinant(glm::dmat4(clipFromWorld));
        if (!finite(clipFromWorld) || !std::isfinite(det) || det == 0.0)
            throw SceneError(what + ": clip_from_view times view_from_world is " +
                             (finite(clipFromWorld) ? "singular (determinant 0): it sees nothing"
                                                    : "not finite"));
    }
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& o = scene.objects[i];
        const std::string what = where + ": objects[" + std::to_string(i) + "] '" + o.name + "'";
        if (!finite(o.worldFromObject)) throw SceneError(what + ": its transform is not finite");
        if (glm::determinant(glm::dmat4(o.worldFromObject)) == 0.0)
            throw SceneError(what + ": its transform is singular (a zero scale?): it would draw "
                                    "nothing");
        const Mesh& mesh = scene.meshes.at(o.mesh);
        if (mesh.positions.empty()) continue;
        glm::vec3 lo = mesh.positions[0], hi = lo;
        for (const glm::vec3& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
        // The transform is affine or projective: the positions' images lie within those of
        // the bounding box's corners, so finite corners mean finite positions.
        for (int k = 0; k < 8; ++k) {
            const glm::vec4 p(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z, 1.0f);
            if (!finite(o.worldFromObject * p))
                throw SceneError(what + ": its transform takes the mesh's positions beyond "
                                        "float range");
        }
    }
}

void checkSceneRadiance(const Scene& scene, const std::string& where) {
    for (const Material& m : scene.materials) {
        const double bound = radianceBound(m, scene.lights);
        if (bound <= limits::kMaxRadiance) continue;
        char figures[96];
        std::snprintf(figures, sizeof figures, "could reach %.3g, beyond the %.0e", bound,
                      limits::kMaxRadiance);
        throw SceneError(where + ": material '" + base(m).name +
                         "': under the scene's lights its radiance " + figures +
                         " oitref shades (a colour, emissive, shininess or light intensity too "
                         "large?)");
    }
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
