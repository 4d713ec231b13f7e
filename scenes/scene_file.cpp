// Reads JSON scene files (docs/scene-format.md) into scenes, refusing bad input with the key at
// fault.
#include "scene_file.h"

#include "generators.h"
#include "json_parse.h"
#include "json_reader.h"
#include "memory_budget.h"
#include "mesh_import.h"
#include "scene_assembly.h"

#include "raster/limits.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

namespace oitref {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxCount = 10'000'000;  // bounds generator counts: a typo, not a request for RAM

// What rendering keeps per triangle, about: the set-up triangle (~250 B), its share of clip
// vertices and of the mesh, tile lists, and for the ground truth its cover and BVH node share.
constexpr std::uint64_t kBytesPerTriangle = 512;

// Refuses, before anything is generated, geometry of more triangles than the memory available
// can render, by that estimate.
void checkTriangles(const JsonReader& r, std::uint64_t triangles, const std::string& what) {
    const std::uint64_t bytes = memoryAvailable();
    const std::uint64_t budget =
        std::min<std::uint64_t>(bytes / kBytesPerTriangle, limits::kMaxTriangles);
    if (triangles <= budget) return;
    const auto gib = [](double b) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f", b / double(std::uint64_t{1} << 30));
        return std::string(text);
    };
    r.fail(what + " makes " + std::to_string(triangles) + " triangles, about " +
           gib(double(triangles) * double(kBytesPerTriangle)) + " GiB to render (" +
           std::to_string(kBytesPerTriangle) + " B each), more than the " + gib(double(bytes)) +
           " GiB of memory available allow (" + std::to_string(budget) + " triangles)");
}
constexpr int kMaxSegments = 4096;
constexpr int kMaxFrames = 100'000;

std::string readText(const fs::path& file) {
    std::error_code ec;
    if (fs::is_directory(file, ec))
        throw SceneError(file.string() + ": is a folder, not a scene file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw SceneError(file.string() + ": cannot open the scene file");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

Json parseDocument(const fs::path& file) {
    return parseJson(readText(file), file.string());
}

// A mesh reference inside an object, before it becomes objects: `copies` multiplies them.
struct MeshPart {
    std::string suffix;
    std::size_t mesh = 0;
    glm::mat4 objectFromPart{1.0f};
    std::optional<glm::vec3> color;
    std::optional<float> alpha;
};

float positive(const JsonReader& r) {
    const float v = r.number();
    if (!(v > 0.0f)) r.fail("expected a positive number, got " + r.json().dump());
    return v;
}

float positive(JsonReader& parent, std::string_view key, float fallback) {
    const std::optional<JsonReader> r = parent.find(key);
    return r ? positive(*r) : fallback;
}

// A number means the same value on every axis.
glm::vec3 vec3OrNumber(const JsonReader& r) {
    return r.isNumber() ? glm::vec3(r.number()) : r.vec<3>();
}

glm::vec3 color3(JsonReader& parent, std::string_view key, glm::vec3 fallback) {
    const std::optional<JsonReader> r = parent.find(key);
    if (!r) return fallback;
    const glm::vec3 c = r->vec<3>();
    if (glm::any(glm::lessThan(c, glm::vec3(0.0f)))) r->fail("colour components must be >= 0");
    return c;
}

std::uint64_t seed(JsonReader& r) {
    return std::uint64_t(r.integer("seed", 1, 0, std::numeric_limits<int>::max()));
}

// Generators: a name and a function that reads the generator's parameters from the mesh
// object. One table, so a new generator is one function and one row.
using GeneratorRead = std::vector<GeneratedPart> (*)(JsonReader&);

std::vector<GeneratedPart> single(Mesh mesh) {
    std::vector<GeneratedPart> parts(1);
    parts[0].mesh = std::move(mesh);
    return parts;
}

std::vector<GeneratedPart> readQuad(JsonReader& r) {
    const std::optional<JsonReader> size = r.find("size");
    return single(quadMesh(size ? (size->isNumber() ? glm::vec2(size->number()) : size->vec<2>())
                                : glm::vec2(1.0f)));
}

std::vector<GeneratedPart> readBox(JsonReader& r) {
    const std::optional<JsonReader> size = r.find("size");
    return single(boxMesh(size ? vec3OrNumber(*size) : glm::vec3(1.0f)));
}

std::vector<GeneratedPart> readSphere(JsonReader& r) {
    const float radius = positive(r, "radius", 1.0f);
    const int lat = r.integer("lat_segments", 16, 2, kMaxSegments);
    const int lon = r.integer("lon_segments", 32, 3, kMaxSegments);
    checkTriangles(r, 2ull * std::uint64_t(lat) * std::uint64_t(lon), "the sphere");
    return single(sphereMesh(radius, lat, lon));
}

std::vector<GeneratedPart> readTube(JsonReader& r) {
    JsonReader points = r.at("points");
    std::vector<glm::vec3> polyline;
    for (std::size_t i = 0; i < points.size(); ++i) polyline.push_back(points.element(i).vec<3>());
    const float radius = positive(r, "radius", 0.05f);
    const int sides = r.integer("sides", 8, 3, kMaxSegments);
    checkTriangles(r, 2ull * polyline.size() * std::uint64_t(sides), "the tube");
    return single(tubeMesh(polyline, radius, sides));
}

std::vector<GeneratedPart> readHairball(JsonReader& r) {
    const std::uint64_t s = seed(r);
    const int count = r.integer("count", 1000, 1, kMaxCount);
    const float radius = positive(r, "radius", 1.0f);
    const float tubeRadius = positive(r, "tube_radius", 0.005f);
    const int segments = r.integer("segments", 8, 1, kMaxSegments);
    const int sides = r.integer("sides", 4, 3, kMaxSegments);
    checkTriangles(r, 2ull * std::uint64_t(count) * std::uint64_t(segments) * std::uint64_t(sides),
                   "the hairball (" + std::to_string(count) + " tubes of " +
                       std::to_string(segments) + " segments and " + std::to_string(sides) +
                       " sides)");
    return single(hairballMesh(s, count, radius, tubeRadius, segments, sides));
}

std::vector<GeneratedPart> readCyclicTriangles(JsonReader& r) {
    const float size = positive(r, "size", 2.0f);
    const float depth = positive(r, "depth", 0.2f);
    return cyclicTrianglesParts(size, depth);
}

std::vector<GeneratedPart> readSoup(JsonReader& r) {
    const std::uint64_t s = seed(r);
    const int count = r.integer("count", 1000, 1, kMaxCount);
    const float extent = positive(r, "extent", 1.0f);
    const float size = positive(r, "size", 0.3f);
    const std::optional<JsonReader> lo = r.find("alpha_min");
    const std::optional<JsonReader> hi = r.find("alpha_max");
    const float alphaMin = lo ? lo->unitInterval() : 0.2f;
    const float alphaMax = hi ? hi->unitInterval() : 0.8f;
    if (alphaMin > alphaMax) r.fail("alpha_min is greater than alpha_max");
    checkTriangles(r, std::uint64_t(count), "the soup");
    return soupParts(s, count, extent, size, alphaMin, alphaMax);
}

std::vector<GeneratedPart> readPlanes(JsonReader& r) {
    const int n = r.integer("n", 16, 1, kMaxCount);
    const std::optional<JsonReader> a = r.find("alpha");
    const std::string order = r.string("order", "b2f");
    if (order != "b2f" && order != "f2b") r.at("order").fail("expected \"b2f\" or \"f2b\"");
    return planesParts(n, a ? a->unitInterval() : 0.5f, order == "b2f");
}

struct GeneratorRow {
    std::string_view name;
    GeneratorRead read;
};

constexpr GeneratorRow kGenerators[] = {
    {"quad", readQuad}, {"box", readBox},           {"sphere", readSphere},
    {"tube", readTube}, {"hairball", readHairball}, {"cyclic-triangles", readCyclicTriangles},
    {"soup", readSoup}, {"planes", readPlanes},
};

class SceneFileReader {
public:
    explicit SceneFileReader(const fs::path& file)
        : dir_(file.parent_path()), where_(file.string()) {
        scene_.name = file.stem().string();
        scene_.source = file.string();
    }

    Scene read(JsonReader& top) {
        scene_.summary = top.string("summary", "");
        top.string("note", "");
        if (std::optional<JsonReader> camera = top.find("camera")) readCamera(*camera);
        if (std::optional<JsonReader> bg = top.find("background")) {
            const glm::vec4 c = bg->vec<4>();
            if (glm::any(glm::lessThan(c, glm::vec4(0.0f))) || c.a > 1.0f)
                bg->fail("expected straight RGBA with components >= 0 and alpha <= 1");
            scene_.background = {glm::vec3(c) * c.a, c.a};
        }
        if (std::optional<JsonReader> materials = top.find("materials")) readMaterials(*materials);
        JsonReader objects = top.at("objects");
        // As a mesh without triangles is refused: a scene of nothing is a mistake, not a request
        // for a background.
        if (objects.size() == 0) objects.fail("no objects: the scene has nothing to draw");
        readObjects(objects);
        std::uint64_t triangles = 0;
        for (const SceneObject& o : scene_.objects)
            triangles += scene_.meshes[o.mesh].triangleCount();
        checkTriangles(objects, triangles,
                       "the scene's " + std::to_string(scene_.objects.size()) + " objects");
        if (std::optional<JsonReader> lights = top.find("lights")) readLights(*lights);
        if (std::optional<JsonReader> path = top.find("camera_path")) readCameraPath(*path);
        top.finish();
        return std::move(scene_);
    }

private:
    void readCamera(JsonReader& r) {
        Camera& c = scene_.camera;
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
        c.nearPlane = positive(r, "near", c.nearPlane);
        c.farPlane = positive(r, "far", c.farPlane);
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
        viewGiven_ = view.has_value();
    }

    static CameraPose readPose(JsonReader& r, CameraPose pose) {
        pose.eye = r.vec<3>("eye", pose.eye);
        pose.target = r.vec<3>("target", pose.target);
        pose.up = r.vec<3>("up", pose.up);
        const glm::vec3 forward = pose.target - pose.eye;
        if (glm::length(forward) == 0.0f) r.fail("eye and target are the same point");
        if (glm::length(glm::cross(forward, pose.up)) <= 1e-6f * glm::length(forward))
            r.fail("up is parallel to the view direction (or zero)");
        return pose;
    }

    void readMaterials(JsonReader& r) {
        r.expectObject();
        for (const auto& [name, value] : r.json().items()) {
            JsonReader m = r.at(name);
            materialIndex_[name] = addMaterial(scene_, readMaterial(m, name));
        }
        r.finish();
    }

    Material readMaterial(JsonReader& r, const std::string& name) {
        const std::string model = r.string("model", "lambert");
        MaterialBase common;
        common.name = name;
        if (std::optional<JsonReader> a = r.find("alpha")) common.alpha = readAlpha(*a);
        const std::optional<JsonReader> cull = r.find("cull");
        const std::optional<JsonReader> twoSided = r.find("two_sided");
        if (cull && twoSided) r.fail("give cull or two_sided, not both");
        if (cull) {
            const std::string c = cull->string();
            if (c == "back")
                common.cull = CullMode::Back;
            else if (c == "front")
                common.cull = CullMode::Front;
            else if (c == "none")
                common.cull = CullMode::None;
            else
                cull->fail("expected \"back\", \"front\" or \"none\", got \"" + c + "\"");
        }
        if (twoSided && twoSided->boolean()) common.cull = CullMode::None;
        if (const std::optional<JsonReader> cutoff = r.find("alpha_cutoff"))
            common.alphaCutoff = cutoff->unitInterval();
        const glm::vec3 color = color3(r, "color", glm::vec3(1.0f));
        const glm::vec3 emissive = color3(r, "emissive", glm::vec3(0.0f));
        Material out;
        // The fields every model has, on a material of type M.
        const auto make = [&]<class M>() {
            M m;
            static_cast<MaterialBase&>(m) = common;
            m.color = color;
            m.emissive = emissive;
            return m;
        };
        if (model == "blinn-phong") {
            BlinnPhongMaterial m = make.template operator()<BlinnPhongMaterial>();
            m.specular = color3(r, "specular", m.specular);
            m.shininess = positive(r, "shininess", m.shininess);
            out = m;
        } else if (model == "lambert") {
            out = make.template operator()<LambertMaterial>();
        } else if (model == "unlit") {
            out = make.template operator()<UnlitMaterial>();
        } else if (model == "pbr") {
            PbrMaterial m = make.template operator()<PbrMaterial>();
            if (std::optional<JsonReader> rough = r.find("roughness"))
                m.roughness = rough->unitInterval();
            if (std::optional<JsonReader> metal = r.find("metallic"))
                m.metallic = metal->unitInterval();
            out = m;
        } else {
            r.at("model").fail(
                "expected \"unlit\", \"lambert\", \"blinn-phong\" or \"pbr\", got \"" + model +
                "\"");
        }
        r.finish();
        return out;
    }

    AlphaProgram readAlpha(JsonReader& r) const {
        AlphaProgram a;
        if (r.isNumber()) {
            a.value = r.unitInterval();
            return a;
        }
        const std::string kind = r.at("kind").string();
        if (kind == "constant") {
            a.value = r.at("value").unitInterval();
        } else if (kind == "view-depth-fade") {
            a.kind = AlphaProgram::Kind::ViewDepthFade;
            a.nearDepth = r.at("near_depth").number();
            a.farDepth = r.at("far_depth").number();
            a.nearAlpha = r.at("near_alpha").unitInterval();
            a.farAlpha = r.at("far_alpha").unitInterval();
        } else if (kind == "lens") {
            a.kind = AlphaProgram::Kind::ScreenLens;
            const glm::vec2 centre(float(scene_.camera.width), float(scene_.camera.height));
            a.lensCenter = r.vec<2>("center", 0.5f * centre);
            a.lensRadius = positive(r.at("radius"));
            a.lensFeather = r.number("feather", 0.0f);
            if (a.lensFeather < 0.0f) r.at("feather").fail("expected a number >= 0");
            const std::optional<JsonReader> inside = r.find("inside_alpha");
            const std::optional<JsonReader> outside = r.find("outside_alpha");
            a.lensAlpha = inside ? inside->unitInterval() : 0.0f;
            a.value = outside ? outside->unitInterval() : 1.0f;
        } else if (kind == "lens-depth-fade") {
            a.kind = AlphaProgram::Kind::LensDepthFade;
            a.value = r.at("value").unitInterval();
            const glm::vec2 centre(float(scene_.camera.width), float(scene_.camera.height));
            a.lensCenter = r.vec<2>("center", 0.5f * centre);
            a.lensRadius = r.number("radius", 0.0f);
            if (a.lensRadius < 0.0f) r.at("radius").fail("expected a radius >= 0 (0: no lens)");
            a.fadeDistance = r.number("fade_distance", 0.0f);
            if (a.fadeDistance < 0.0f)
                r.at("fade_distance").fail("expected a distance >= 0 (0: no fade)");
        } else if (kind == "fresnel") {
            a.kind = AlphaProgram::Kind::Fresnel;
            a.value = r.at("value").unitInterval();
        } else if (kind == "box") {
            a.kind = AlphaProgram::Kind::WorldBox;
            a.boxMin = r.at("min").vec<3>();
            a.boxMax = r.at("max").vec<3>();
            if (glm::any(glm::greaterThan(a.boxMin, a.boxMax)))
                r.at("max").fail("expected max >= min on every axis");
            a.value = r.at("inside_alpha").unitInterval();
            const std::optional<JsonReader> outside = r.find("outside_alpha");
            a.outsideAlpha = outside ? outside->unitInterval() : 1.0f;
        } else {
            r.at("kind").fail("expected \"constant\", \"view-depth-fade\", \"lens\", "
                              "\"lens-depth-fade\", \"fresnel\" or \"box\", got \"" +
                              kind + "\"");
        }
        r.finish();
        return a;
    }

    void readObjects(JsonReader r) {
        for (std::size_t i = 0; i < r.size(); ++i) {
            JsonReader o = r.element(i);
            o.expectObject();
            const std::string name = o.string("name", "object" + std::to_string(i));
            const std::uint32_t material = objectMaterial(o.at("material"), name);
            const glm::mat4 worldFromObject = readTransform(o);
            JsonReader mesh = o.at("mesh");
            const std::vector<MeshPart> parts = readMesh(mesh);
            o.finish();
            for (const MeshPart& p : parts)
                addObject(scene_, name, p.mesh, material, worldFromObject * p.objectFromPart,
                          p.suffix, p.color, p.alpha);
        }
    }

    std::uint32_t objectMaterial(JsonReader r, const std::string& objectName) {
        if (r.isObject()) return addMaterial(scene_, readMaterial(r, objectName));
        const std::string name = r.string();
        const auto it = materialIndex_.find(name);
        if (it == materialIndex_.end()) {
            std::string known;
            for (const auto& [k, v] : materialIndex_) known += (known.empty() ? "" : ", ") + k;
            r.fail("unknown material \"" + name +
                   "\" (materials: " + (known.empty() ? "none" : known) + ")");
        }
        return it->second;
    }

    static glm::mat4 readTransform(JsonReader& o) {
        const std::optional<JsonReader> matrix = o.find("matrix");
        const std::optional<JsonReader> transform = o.find("transform");
        if (matrix && transform) o.fail("give transform or matrix, not both");
        if (matrix) return matrix->matrix();
        if (!transform) return glm::mat4(1.0f);
        JsonReader t = *transform;
        glm::mat4 m = glm::translate(glm::mat4(1.0f), t.vec<3>("translate", glm::vec3(0.0f)));
        const std::optional<JsonReader> euler = t.find("rotate_deg");
        const std::optional<JsonReader> axis = t.find("axis");
        const std::optional<JsonReader> angle = t.find("angle_deg");
        if (euler && (axis || angle)) t.fail("give rotate_deg or axis + angle_deg, not both");
        if (axis.has_value() != angle.has_value()) t.fail("axis and angle_deg go together");
        if (euler) {
            // Rotations about x, then y, then z (fixed axes): M = Rz Ry Rx.
            const glm::vec3 deg = euler->vec<3>();
            m = glm::rotate(m, glm::radians(deg.z), glm::vec3(0, 0, 1));
            m = glm::rotate(m, glm::radians(deg.y), glm::vec3(0, 1, 0));
            m = glm::rotate(m, glm::radians(deg.x), glm::vec3(1, 0, 0));
        }
        if (axis) {
            const glm::vec3 a = axis->vec<3>();
            if (glm::length(a) == 0.0f) axis->fail("the rotation axis is zero");
            m = glm::rotate(m, glm::radians(angle->number()), glm::normalize(a));
        }
        if (const std::optional<JsonReader> scale = t.find("scale")) {
            const glm::vec3 s = vec3OrNumber(*scale);
            if (glm::any(glm::equal(s, glm::vec3(0.0f)))) scale->fail("a scale of 0 flattens");
            m = glm::scale(m, s);
        }
        t.finish();
        return m;
    }

    std::vector<MeshPart> readMesh(JsonReader& r) {
        r.expectObject();
        const int kinds = int(r.has("file")) + int(r.has("generator")) + int(r.has("positions"));
        if (kinds != 1) r.fail("a mesh needs exactly one of file, generator or positions");
        std::vector<MeshPart> parts;
        if (r.has("file")) {
            JsonReader f = r.at("file");
            parts.push_back({"", fileMesh(f), glm::mat4(1.0f), {}, {}});
        } else if (r.has("positions")) {
            parts.push_back({"", inlineMesh(r), glm::mat4(1.0f), {}, {}});
        } else {
            JsonReader g = r.at("generator");
            const std::string name = g.string();
            if (name == "copies") {
                parts = readCopies(r);
            } else {
                const GeneratorRow* row = nullptr;
                for (const GeneratorRow& candidate : kGenerators)
                    if (candidate.name == name) row = &candidate;
                if (!row) g.fail("unknown generator \"" + name + "\" (" + generatorNames() + ")");
                std::vector<GeneratedPart> generated;
                try {
                    generated = row->read(r);
                } catch (const std::invalid_argument& e) {
                    r.fail(e.what());
                }
                for (GeneratedPart& p : generated)
                    parts.push_back(
                        {p.suffix,
                         addMesh(scene_, std::move(p.mesh), where_ + ": " + r.path() + p.suffix),
                         glm::mat4(1.0f), p.color, p.alpha});
            }
        }
        r.finish();
        return parts;
    }

    static std::string generatorNames() {
        std::string names;
        for (const GeneratorRow& row : kGenerators) names += std::string(row.name) + ", ";
        return names + "copies";
    }

    // `copies` repeats another mesh spec, so it reads meshes itself rather than sitting in
    // the generator table.
    std::vector<MeshPart> readCopies(JsonReader& r) {
        JsonReader inner = r.at("mesh");
        const std::vector<MeshPart> source = readMesh(inner);
        const int count = r.integer("count", 10, 1, kMaxCount);
        std::uint64_t each = 0;
        for (const MeshPart& p : source) each += scene_.meshes[p.mesh].triangleCount();
        checkTriangles(r, each * std::uint64_t(count),
                       std::to_string(count) + " copies of " + std::to_string(each) + " triangles");
        const glm::vec3 offset = r.at("offset").vec<3>();
        const glm::vec3 from = color3(r, "color_from", glm::vec3(0, 1, 1));
        const glm::vec3 to = color3(r, "color_to", glm::vec3(1, 0, 1));
        const std::optional<JsonReader> a = r.find("alpha");
        const std::optional<float> alpha =
            a ? std::optional<float>(a->unitInterval()) : std::nullopt;
        std::vector<MeshPart> parts;
        const std::vector<CopyLook> looks = copyLooks(count, offset, from, to);
        for (std::size_t i = 0; i < looks.size(); ++i)
            for (const MeshPart& p : source)
                parts.push_back(
                    {(std::ostringstream() << '[' << i << ']' << p.suffix).str(), p.mesh,
                     glm::translate(glm::mat4(1.0f), looks[i].offset) * p.objectFromPart,
                     looks[i].color, alpha ? alpha : p.alpha});
        return parts;
    }

    std::size_t fileMesh(const JsonReader& f) {
        const fs::path given = f.string();
        const fs::path path = (given.is_absolute() ? given : dir_ / given).lexically_normal();
        // Objects that share a file share its mesh.
        const auto it = fileMeshes_.find(path.string());
        if (it != fileMeshes_.end()) return it->second;
        Mesh mesh;
        try {
            mesh = importMesh(path);
        } catch (const SceneError& e) {
            f.fail(e.what());
        }
        scene_.meshes.push_back(std::move(mesh));
        return fileMeshes_[path.string()] = scene_.meshes.size() - 1;
    }

    std::size_t inlineMesh(JsonReader& r) {
        Mesh m;
        const auto vectors = [&](std::string_view key, auto& out) {
            const std::optional<JsonReader> a = r.find(key);
            if (!a) return;
            using Vec = typename std::decay_t<decltype(out)>::value_type;
            const std::vector<float> v = a->numbers();
            const auto n = std::size_t(Vec::length());
            if (v.size() % n != 0)
                a->fail(std::to_string(v.size()) + " numbers is not a multiple of " +
                        std::to_string(n));
            for (std::size_t i = 0; i < v.size(); i += n) {
                Vec e;
                for (std::size_t k = 0; k < n; ++k) e[int(k)] = v[i + k];
                out.push_back(e);
            }
        };
        vectors("positions", m.positions);
        vectors("normals", m.normals);
        vectors("uvs", m.uvs);
        m.indices = r.at("indices").indices();
        return addMesh(scene_, std::move(m), where_ + ": " + r.path());
    }

    void readLights(JsonReader& r) {
        LightSet& l = scene_.lights;
        l.ambient = color3(r, "ambient", l.ambient);
        if (std::optional<JsonReader> points = r.find("point")) {
            for (std::size_t i = 0; i < points->size(); ++i) {
                JsonReader p = points->element(i);
                PointLight light;
                light.position = p.at("position").vec<3>();
                light.color = color3(p, "color", light.color);
                light.intensity = p.number("intensity", light.intensity);
                light.range = p.number("range", light.range);
                if (light.range < 0.0f) p.at("range").fail("expected a range >= 0 (0: unbounded)");
                p.finish();
                l.points.push_back(light);
            }
        }
        if (std::optional<JsonReader> spots = r.find("spot")) {
            for (std::size_t i = 0; i < spots->size(); ++i) {
                JsonReader p = spots->element(i);
                SpotLight light;
                light.position = p.at("position").vec<3>();
                light.direction = p.at("direction").vec<3>();
                if (glm::length(light.direction) == 0.0f) p.at("direction").fail("zero direction");
                light.direction = glm::normalize(light.direction);
                light.color = color3(p, "color", light.color);
                light.intensity = p.number("intensity", light.intensity);
                light.range = p.number("range", light.range);
                if (light.range < 0.0f) p.at("range").fail("expected a range >= 0 (0: unbounded)");
                const float inner = p.number("inner_deg", 20.0f);
                const float outer = p.number("outer_deg", 30.0f);
                if (!(inner >= 0.0f && inner < outer && outer <= 180.0f))
                    p.fail("expected 0 <= inner_deg < outer_deg <= 180");
                light.cosInner = std::cos(glm::radians(inner));
                light.cosOuter = std::cos(glm::radians(outer));
                p.finish();
                l.spots.push_back(light);
            }
        }
        if (std::optional<JsonReader> dirs = r.find("directional")) {
            for (std::size_t i = 0; i < dirs->size(); ++i) {
                JsonReader d = dirs->element(i);
                DirectionalLight light;
                light.direction = d.at("direction").vec<3>();
                if (glm::length(light.direction) == 0.0f) d.at("direction").fail("zero direction");
                light.color = color3(d, "color", light.color);
                light.intensity = d.number("intensity", light.intensity);
                d.finish();
                l.directionals.push_back(light);
            }
        }
        r.finish();
    }

    void readCameraPath(JsonReader& r) {
        if (viewGiven_) r.fail("a camera path needs a look-at camera, not view_from_world");
        if (r.isArray()) {
            for (std::size_t i = 0; i < r.size(); ++i) {
                JsonReader pose = r.element(i);
                scene_.cameraPath.push_back(readPose(pose, scene_.camera.pose));
                pose.finish();
            }
            if (scene_.cameraPath.empty()) r.fail("the camera path is empty");
            return;
        }
        JsonReader pan = r.at("pan");
        r.finish();
        // The eye circles the target about +y, starting by default where the camera is.
        const CameraPose& start = scene_.camera.pose;
        const glm::vec3 target = pan.vec<3>("target", start.target);
        const glm::vec3 offset = start.eye - target;
        const float radius = positive(pan, "radius", glm::length(glm::vec2(offset.x, offset.z)));
        const float height = pan.number("height", offset.y);
        const float from = pan.number("from_deg", glm::degrees(std::atan2(offset.x, offset.z)));
        const float step = pan.number("step_deg", 5.0f);
        const int frames = pan.at("frames").integer(1, kMaxFrames);
        pan.finish();
        for (int k = 0; k < frames; ++k) {
            const float theta = glm::radians(from + step * float(k));
            CameraPose pose = start;
            pose.target = target;
            pose.eye =
                target + glm::vec3(radius * std::sin(theta), height, radius * std::cos(theta));
            scene_.cameraPath.push_back(pose);
        }
    }

    Scene scene_;
    fs::path dir_;
    std::string where_;
    std::map<std::string, std::uint32_t> materialIndex_;
    std::map<std::string, std::size_t> fileMeshes_;
    bool viewGiven_ = false;
};

Json loadDocument(const fs::path& file, const ParameterOverrides& overrides) {
    Json doc = parseDocument(file);
    const std::string where = file.string();
    if (!doc.is_object()) JsonReader(doc, "", where).fail("a scene file holds a JSON object");
    Json defaults = Json::object();
    if (doc.contains("parameters")) {
        JsonReader(doc["parameters"], "parameters", where).expectObject();
        defaults = doc["parameters"];
        doc.erase("parameters");
    }
    substituteParameters(doc, resolveParameters(defaults, overrides, where), where);
    return doc;
}

}  // namespace

Scene readSceneFile(const fs::path& file, const ParameterOverrides& overrides) {
    const Json doc = loadDocument(file, overrides);
    JsonReader top(doc, "", file.string());
    return SceneFileReader(file).read(top);
}

std::string readSceneSummary(const fs::path& file) {
    try {
        const Json doc = parseDocument(file);
        if (doc.is_object() && doc.contains("summary") && doc["summary"].is_string())
            return doc["summary"].get<std::string>();
        return "(no summary)";
    } catch (const SceneError& e) {
        return std::string("(unreadable: ") + e.what() + ")";
    }
}

}  // namespace oitref
