// Appending checked meshes, materials and objects to a Scene, copying the material for a part's
// own colour or alpha (scene_assembly.h).
#include "scene_assembly.h"

#include "mesh_check.h"

namespace oitref {

Material withLook(Material base, const std::string& name, std::optional<glm::vec3> color,
                  std::optional<float> alpha) {
    std::visit(
        [&](auto& m) {
            m.name = name;
            if (color) m.color = *color;
            if (alpha) {
                m.alpha = AlphaProgram{};
                m.alpha.value = *alpha;
            }
        },
        base);
    return base;
}

std::uint32_t addMaterial(Scene& scene, Material material) {
    scene.materials.push_back(std::move(material));
    return std::uint32_t(scene.materials.size() - 1);
}

std::size_t addMesh(Scene& scene, Mesh mesh, const std::string& where) {
    checkMesh(mesh, where);
    scene.meshes.push_back(std::move(mesh));
    return scene.meshes.size() - 1;
}

void addObject(Scene& scene, const std::string& name, std::size_t mesh, std::uint32_t material,
               const glm::mat4& worldFromObject, const std::string& suffix,
               std::optional<glm::vec3> color, std::optional<float> alpha) {
    if (color || alpha) {
        const Material& m = scene.materials.at(material);
        material = addMaterial(scene, withLook(m, base(m).name + suffix, color, alpha));
    }
    SceneObject object{name + suffix, mesh, material, worldFromObject,
                       std::uint32_t(scene.objects.size())};
    scene.objects.push_back(std::move(object));
}

void addGeneratedParts(Scene& scene, std::vector<GeneratedPart> parts, const std::string& name,
                       std::uint32_t material, const glm::mat4& worldFromObject,
                       const std::string& where) {
    for (GeneratedPart& part : parts) {
        const std::size_t mesh = addMesh(scene, std::move(part.mesh), where + part.suffix);
        addObject(scene, name, mesh, material, worldFromObject, part.suffix, part.color,
                  part.alpha);
    }
}

}  // namespace oitref
