// The glTF files of the loader's hostile tests (gltf_builder.h).
#include "gltf_builder.h"

#include <cstring>

namespace oitref::test {

std::string quadBytes() {
    const float p[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const std::uint16_t i[6] = {0, 1, 2, 0, 2, 3};
    std::string b(60, '\0');
    std::memcpy(b.data(), p, 48);
    std::memcpy(b.data() + 48, i, 12);
    return b;
}

std::string base64(const std::string& bytes) {
    static const char* const d = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t k = 0; k < bytes.size(); k += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - k);
        std::uint32_t v = 0;
        for (std::size_t j = 0; j < 3; ++j) v = v << 8 | (j < n ? std::uint8_t(bytes[k + j]) : 0u);
        for (std::size_t j = 0; j < 4; ++j) out += j <= n ? d[v >> (18 - 6 * j) & 63] : '=';
    }
    return out;
}

nlohmann::ordered_json quadGltf(const std::optional<std::string>& uri) {
    using J = nlohmann::ordered_json;
    J buffer = {{"byteLength", 60}};
    if (uri) buffer["uri"] = *uri;
    return {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
            {"buffers", {buffer}},
            {"bufferViews",
             {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}},
              {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 12}}}},
            {"accessors",
             {{{"bufferView", 0},
               {"componentType", 5126},
               {"count", 4},
               {"type", "VEC3"},
               {"min", {0, 0, 0}},
               {"max", {1, 1, 0}}},
              {{"bufferView", 1}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
            {"materials",
             {{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1, 1, 0.5}}}},
               {"alphaMode", "BLEND"}}}}};
}

void makeTextured(nlohmann::ordered_json& quad, const nlohmann::ordered_json& image,
                  const nlohmann::ordered_json& sampler) {
    std::string uvs(sizeof kQuadUvs, '\0');
    std::memcpy(uvs.data(), kQuadUvs, sizeof kQuadUvs);
    quad["buffers"].push_back({{"byteLength", uvs.size()},
                               {"uri", "data:application/octet-stream;base64," + base64(uvs)}});
    quad["bufferViews"].push_back({{"buffer", 1}, {"byteLength", uvs.size()}});
    quad["accessors"].push_back(
        {{"bufferView", 2}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}});
    auto& primitive = quad["meshes"][0]["primitives"][0];
    primitive["attributes"]["TEXCOORD_0"] = quad["accessors"].size() - 1;
    primitive["material"] = 0;
    quad["images"] = nlohmann::ordered_json::array({image});
    quad["textures"] = nlohmann::ordered_json::array({{{"source", 0}}});
    if (!sampler.is_null()) {
        quad["samplers"] = nlohmann::ordered_json::array({sampler});
        quad["textures"][0]["sampler"] = 0;
    }
    quad["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
}

std::string u32(std::uint32_t v) {
    return std::string(reinterpret_cast<const char*>(&v), 4);
}

std::string glbContainer(const nlohmann::ordered_json& json, const std::string& bin,
                         std::optional<std::uint32_t> length) {
    std::string j = json.dump();
    while (j.size() % 4) j += ' ';
    std::string b = bin;
    while (b.size() % 4) b += '\0';
    std::string body = u32(std::uint32_t(j.size())) + "JSON" + j;
    if (!bin.empty()) body += u32(std::uint32_t(b.size())) + std::string("BIN\0", 4) + b;
    const std::uint32_t total = std::uint32_t(12 + body.size());
    return "glTF" + u32(2) + u32(length.value_or(total)) + body;
}

}  // namespace oitref::test
