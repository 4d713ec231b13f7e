// The textures of a glTF 2.0 document's materials (glTF 2.0 specification, "Texture Data",
// "Samplers", and KHR_texture_transform), as oitref's texture slots: each image decoded once
// per encoding (sRGB for base colour and emissive, linear for metallic-roughness, as the
// specification says of each), its
// sampler mapped by Sampler::fromGltf, its transform by UvTransform. For a document that passed
// checkGltfFile.
#pragma once

#include "gltf_data.h"
#include "shading/material.h"
#include "texture_file.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace oitref {

class GltfTextures {
public:
    explicit GltfTextures(GltfData& data, const Json& json) : data_(data), json_(json) {}

    // A textureInfo and the texture coordinate set it reads (its texCoord, or the one
    // KHR_texture_transform gives instead).
    struct Bound {
        TextureSlot slot;
        std::size_t texCoord = 0;
    };
    // The textureInfo `info` found at `key`; nothing for a texture whose image comes from an
    // extension (no `source`). Throws SceneError naming the image for one that cannot be read.
    std::optional<Bound> read(const Json& info, TextureEncoding encoding, const std::string& key);

private:
    GltfData& data_;
    const Json& json_;
    // By the image's file (or its place in the document) and encoding: a file that several
    // images name is decoded once.
    std::map<std::pair<std::string, TextureEncoding>, std::shared_ptr<const Texture>> loaded_;
    std::uint64_t bytes_ = 0;  // what the decoded textures hold (chargeTextureMemory)
};

}  // namespace oitref
