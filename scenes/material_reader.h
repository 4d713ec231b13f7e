// A scene file's material (docs/scene-format.md "Materials"): its model, colours, culling,
// alpha program and mode, textures and their samplers, and model parameters, read from JSON
// with the key at fault named.
#pragma once

#include "json_reader.h"

#include "shading/material.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>

namespace oitref {

// Where a scene's texture files are: `resolve` turns a texture's `file` key into the file to
// read (the scene file's rule, scenes/input_file.h resolveReference); a file that several
// materials name, with the same encoding and mip setting, is read once.
struct TextureFiles {
    std::function<std::filesystem::path(const JsonReader& file)> resolve;
    std::map<std::string, std::shared_ptr<const Texture>> loaded;
    std::uint64_t bytes = 0;  // what the scene's textures hold (chargeTextureMemory)
};

// `viewport` (width, height in pixels) places a lens alpha's default centre.
Material readMaterial(JsonReader& r, const std::string& name, glm::vec2 viewport,
                      TextureFiles& textures);

// A sampler object (docs/scene-format.md "Textures"): every key optional, Sampler's defaults.
Sampler readSampler(JsonReader r);
// A texture's `transform` object: `offset`, `rotation`, `scale`, each optional.
UvTransform readTransform(JsonReader r);
// The same objects with every key, which read back as the same values (frame.json's textures).
Json samplerJson(const Sampler& s);
Json transformJson(const UvTransform& t);

}  // namespace oitref
