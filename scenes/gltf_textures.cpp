// Reading a glTF document's material textures into texture slots (gltf_textures.h).
#include "gltf_textures.h"

#include "scene_error.h"

#include <stdexcept>

namespace oitref {

std::optional<GltfTextures::Bound> GltfTextures::read(const Json& info, TextureEncoding encoding,
                                                      const std::string& key) {
    const std::size_t index = info.at("index").get<std::size_t>();
    const Json& texture = json_.at("textures").at(index);
    if (!texture.contains("source")) return std::nullopt;
    const std::size_t image = texture["source"].get<std::size_t>();
    Bound b;
    std::string name;
    std::string bytes = data_.image(image, name);
    auto it = loaded_.find({name, encoding});
    if (it == loaded_.end()) {
        // Every level: a sampler without mipmaps reads level 0 only (its maxLod is 0.25).
        it = loaded_
                 .emplace(std::pair(name, encoding),
                          readTextureImage(std::move(bytes), name, encoding, true))
                 .first;
        chargeTextureMemory(bytes_, *it->second, name);
    }
    b.slot.texture = it->second;
    b.slot.source = "images[" + std::to_string(image) + "]";
    if (const Json& images = json_.at("images");
        images[image].contains("uri") &&
        images[image]["uri"].get<std::string>().rfind("data:", 0) != 0)
        b.slot.source = images[image]["uri"].get<std::string>();
    if (texture.contains("sampler")) {
        const Json& s = json_.at("samplers").at(texture["sampler"].get<std::size_t>());
        try {
            b.slot.sampler = Sampler::fromGltf(s.value("magFilter", 0), s.value("minFilter", 0),
                                               s.value("wrapS", 0), s.value("wrapT", 0));
        } catch (const std::invalid_argument& e) {
            throw SceneError(key + ": " + e.what());
        }
    }
    b.texCoord = info.value("texCoord", std::size_t(0));
    if (info.contains("extensions") && info["extensions"].contains("KHR_texture_transform")) {
        const Json& t = info["extensions"]["KHR_texture_transform"];
        const auto pair = [&](const char* member, float fallback) {
            return t.contains(member)
                       ? glm::vec2(t[member][0].get<float>(), t[member][1].get<float>())
                       : glm::vec2(fallback);
        };
        b.slot.transform =
            UvTransform(pair("offset", 0.0f), t.value("rotation", 0.0f), pair("scale", 1.0f));
        b.texCoord = t.value("texCoord", b.texCoord);
    }
    return b;
}

}  // namespace oitref
