// Reads JSON scene files (docs/scene-format.md) into scenes, refusing bad input with the key at
// fault: the document, its parameters, objects, transforms and meshes. Each other kind has its
// reader beside it: camera_reader.h, material_reader.h, light_reader.h, generator_reader.h.
#include "scene_file.h"

#include "camera_reader.h"
#include "generator_reader.h"
#include "input_file.h"
#include "json_parse.h"
#include "json_reader.h"
#include "light_reader.h"
#include "material_reader.h"
#include "mesh_import.h"
#include "scene_assembly.h"

#include <glm/gtc/matrix_transform.hpp>

#include <map>
#include <optional>
#include <sstream>

namespace oitref {

namespace {

namespace fs = std::filesystem;

Json parseDocument(const fs::path& file) {
    return parseJson(readInputFile(file, "scene file"), file.string());
}

// A mesh reference inside an object, before it becomes objects: `copies` multiplies them.
struct MeshPart {
    std::string suffix;
    std::size_t mesh = 0;
    glm::mat4 objectFromPart{1.0f};
    std::optional<glm::vec3> color;
    std::optional<float> alpha;
};

class SceneFileReader {
public:
    SceneFileReader(const fs::path& file, MeshReferences references)
        : file_(file), where_(file.string()), references_(references) {
        scene_.name = file.stem().string();
        scene_.source = file.string();
        textures_.resolve = [this](const JsonReader& f) {
            return referencedFile(f, "texture file");
        };
    }

    Scene read(JsonReader& top) {
        scene_.summary = top.string("summary", "");
        top.string("note", "");
        if (std::optional<JsonReader> camera = top.find("camera"))
            viewGiven_ = readCamera(*camera, scene_.camera);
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
        if (std::optional<JsonReader> lights = top.find("lights"))
            readLights(*lights, scene_.lights);
        if (std::optional<JsonReader> path = top.find("camera_path"))
            readCameraPath(*path, scene_.camera, viewGiven_, scene_.cameraPath);
        top.finish();
        return std::move(scene_);
    }

private:
    glm::vec2 viewport() const { return {float(scene_.camera.width), float(scene_.camera.height)}; }

    void readMaterials(JsonReader& r) {
        r.expectObject();
        for (auto& [name, m] : r.members())
            materialIndex_[name] =
                addMaterial(scene_, readMaterial(m, name, viewport(), textures_));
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
        if (r.isObject())
            return addMaterial(scene_, readMaterial(r, objectName, viewport(), textures_));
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
            const glm::vec3 s = scale->vec3OrNumber();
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
                const GeneratorRead generate = findGenerator(name);
                if (!generate)
                    g.fail("unknown generator \"" + name + "\" (" + generatorNames() + ", copies)");
                std::vector<GeneratedPart> generated;
                try {
                    generated = generate(r);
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

    // `copies` repeats another mesh spec, so it reads meshes itself rather than sitting in
    // the generator table.
    std::vector<MeshPart> readCopies(JsonReader& r) {
        JsonReader inner = r.at("mesh");
        const std::vector<MeshPart> source = readMesh(inner);
        const int count = r.integer("count", 10, 1, kMaxGeneratorCount);
        std::uint64_t each = 0;
        for (const MeshPart& p : source) each += scene_.meshes[p.mesh].triangleCount();
        checkTriangles(r, each * std::uint64_t(count),
                       std::to_string(count) + " copies of " + std::to_string(each) + " triangles");
        const glm::vec3 offset = r.at("offset").vec<3>();
        const glm::vec3 from = r.color("color_from", glm::vec3(0, 1, 1));
        const glm::vec3 to = r.color("color_to", glm::vec3(1, 0, 1));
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

    // The file a mesh's or texture's `file` key names, relative to the scene file, under the
    // rule of `references_`.
    fs::path referencedFile(const JsonReader& f, std::string_view what) const {
        const fs::path given = f.string();
        return references_ == MeshReferences::Anywhere
                   ? (given.is_absolute() ? given : file_.parent_path() / given).lexically_normal()
                   : resolveReference(file_, f.string(), what, where_ + ": " + f.path());
    }

    std::size_t fileMesh(const JsonReader& f) {
        const fs::path path = referencedFile(f, "mesh file");
        // Objects that share a file share its mesh.
        const auto it = fileMeshes_.find(path.string());
        if (it != fileMeshes_.end()) return it->second;
        Mesh mesh;
        try {
            mesh = importMesh(path, references_ == MeshReferences::Anywhere ? MeshFormats::Any
                                                                            : MeshFormats::Checked);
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
        vectors("uvs1", m.uvs1);
        m.indices = r.at("indices").indices();
        return addMesh(scene_, std::move(m), where_ + ": " + r.path());
    }

    Scene scene_;
    fs::path file_;
    std::string where_;
    MeshReferences references_;
    std::map<std::string, std::uint32_t> materialIndex_;
    std::map<std::string, std::size_t> fileMeshes_;
    TextureFiles textures_;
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

Scene readSceneFile(const fs::path& file, const ParameterOverrides& overrides,
                    MeshReferences references) {
    const Json doc = loadDocument(file, overrides);
    JsonReader top(doc, "", file.string());
    return SceneFileReader(file, references).read(top);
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
