// Adding meshes, materials and objects to a Scene, shared by the file loader and the built-in
// scenes: a part that sets its own colour or alpha gets its own copy of the object's material.
#pragma once

#include "generators.h"
#include "scene.h"

#include <optional>
#include <string>
#include <vector>

namespace oitref {

// `base` renamed, with its colour and/or alpha replaced; an alpha replaces any alpha program
// by a constant.
Material withLook(Material base, const std::string& name, std::optional<glm::vec3> color,
                  std::optional<float> alpha);

// Appends and returns the index.
std::uint32_t addMaterial(Scene& scene, Material material);

// Checks `mesh` (a failure names `where`), appends it and returns its index.
std::size_t addMesh(Scene& scene, Mesh mesh, const std::string& where);

// Appends an object (objectId = its index in scene.objects); with a colour or alpha it gets
// a copy of `material` named after the material and `suffix`.
void addObject(Scene& scene, const std::string& name, std::size_t mesh, std::uint32_t material,
               const glm::mat4& worldFromObject, const std::string& suffix = {},
               std::optional<glm::vec3> color = {}, std::optional<float> alpha = {});

// One object per part, named name + suffix.
void addGeneratedParts(Scene& scene, std::vector<GeneratedPart> parts, const std::string& name,
                       std::uint32_t material, const glm::mat4& worldFromObject,
                       const std::string& where);

}  // namespace oitref
