// Reading a checked glTF document's buffers, accessors and images (gltf_data.h).
#include "gltf_data.h"

#include "input_file.h"
#include "scene_error.h"

#include <array>
#include <cmath>
#include <cstring>

namespace oitref {

namespace fs = std::filesystem;

std::string decodeDataUri(std::string_view uri, const std::string& where) {
    const std::size_t comma = uri.find(',');
    const std::string_view header = uri.substr(0, comma);
    if (!uri.starts_with("data:") || comma == std::string_view::npos ||
        !header.ends_with(";base64"))
        throw SceneError(where + ": a data URI that is not base64");
    static const std::array<int, 256> kValue = [] {
        std::array<int, 256> v{};
        v.fill(-1);
        const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (int i = 0; i < 64; ++i) v[static_cast<unsigned char>(digits[i])] = i;
        return v;
    }();
    const std::string_view data = uri.substr(comma + 1);
    std::string out;
    out.reserve(data.size() / 4 * 3);
    std::uint32_t bits = 0;
    int held = 0;
    std::size_t padding = 0;
    for (const char c : data) {
        if (c == '=') {
            ++padding;
            continue;
        }
        const int v = kValue[static_cast<unsigned char>(c)];
        if (v < 0 || padding > 0)
            throw SceneError(where + ": a data URI holding a character that is not base64, or "
                                     "one after '='");
        bits = bits << 6 | std::uint32_t(v);
        held += 6;
        if (held >= 8) {
            held -= 8;
            out.push_back(char((bits >> held) & 0xFF));
        }
    }
    if (data.size() % 4 != 0 || padding > 2)
        throw SceneError(where + ": a data URI whose base64 length is not a multiple of 4");
    return out;
}

GltfData::GltfData(const GltfFile& document, const fs::path& file)
    : json_(document.json), file_(file), name_(file.string()) {
    // Only a material's texture reads the buffers here (its image, its coordinates): without
    // one, no copy.
    bool textured = false;
    for (const Json& m : document.json.value("materials", Json::array())) {
        if (!m.is_object()) continue;
        const Json* pbr =
            m.contains("pbrMetallicRoughness") && m["pbrMetallicRoughness"].is_object()
                ? &m["pbrMetallicRoughness"]
                : nullptr;
        textured = textured || m.contains("emissiveTexture") ||
                   (pbr && (pbr->contains("baseColorTexture") ||
                            pbr->contains("metallicRoughnessTexture")));
    }
    if (document.binLength && textured)
        bin_ = std::string_view(document.bytes).substr(document.binOffset, *document.binLength);
}

std::string_view GltfData::buffer(std::size_t b) {
    const Json& buffer = json_.at("buffers").at(b);
    if (!buffer.contains("uri")) return bin_;  // checked: buffer 0 of a GLB with a BIN chunk
    auto it = buffers_.find(b);
    if (it == buffers_.end()) {
        const std::string uri = buffer["uri"].get<std::string>();
        const std::string key = name_ + ": buffers[" + std::to_string(b) + "].uri";
        it = buffers_
                 .emplace(b, uri.rfind("data:", 0) == 0
                                 ? decodeDataUri(uri, key)
                                 : readInputFile(
                                       resolveReference(file_, *percentDecoded(uri), "buffer", key),
                                       "buffer"))
                 .first;
    }
    return it->second;
}

std::string_view GltfData::view(std::size_t v) {
    const Json& view = json_.at("bufferViews").at(v);
    const std::string_view b = buffer(view.at("buffer").get<std::size_t>());
    const std::size_t offset = view.value("byteOffset", std::size_t(0));
    const std::size_t length = view.at("byteLength").get<std::size_t>();
    if (offset > b.size() || length > b.size() - offset)
        throw SceneError(name_ + ": bufferViews[" + std::to_string(v) +
                         "] lies beyond the bytes its buffer holds");
    return b.substr(offset, length);
}

GltfData::Elements GltfData::elements(std::size_t a, const std::string& key) {
    const Json& accessor = json_.at("accessors").at(a);
    Elements e;
    e.count = accessor.at("count").get<std::size_t>();
    e.componentType = accessor.at("componentType").get<std::uint64_t>();
    e.normalized = accessor.value("normalized", false);
    e.type = accessor.at("type").get<std::string>();
    const std::size_t component = e.componentType == 5126 || e.componentType == 5125   ? 4
                                  : e.componentType == 5122 || e.componentType == 5123 ? 2
                                                                                       : 1;
    const std::size_t element = component * (e.type == "VEC2" ? 2 : e.type == "VEC3" ? 3 : 1);
    if (!accessor.contains("bufferView")) {  // all zeros ("Accessors"; sparse ones are refused)
        zeros_.assign(e.count * element, '\0');
        e.bytes = zeros_;
        e.stride = element;
        return e;
    }
    const std::size_t v = accessor["bufferView"].get<std::size_t>();
    const std::string_view bytes = view(v);
    e.stride = std::max(json_["bufferViews"][v].value("byteStride", std::size_t(0)), element);
    const std::size_t offset = accessor.value("byteOffset", std::size_t(0));
    // Checked by checkGltfFile; again here, as what follows reads memory.
    if (e.count > 0 && (offset > bytes.size() || element > bytes.size() - offset ||
                        (e.count - 1) > (bytes.size() - offset - element) / e.stride))
        throw SceneError(name_ + ": " + key + ": the accessor reaches beyond its buffer view");
    e.bytes = bytes.substr(offset);
    return e;
}

std::vector<glm::vec2> GltfData::texcoords(std::size_t a, const std::string& key) {
    const Elements e = elements(a, key);
    const bool fl = e.componentType == 5126;
    const bool unorm = e.normalized && (e.componentType == 5121 || e.componentType == 5123);
    if (e.type != "VEC2" || !(fl || unorm))
        throw SceneError(name_ + ": " + key +
                         ": texture coordinates must be VEC2 of FLOAT, or of normalized "
                         "UNSIGNED_BYTE or UNSIGNED_SHORT");
    std::vector<glm::vec2> out(e.count);
    for (std::size_t i = 0; i < e.count; ++i) {
        const char* p = e.bytes.data() + i * e.stride;
        for (int c = 0; c < 2; ++c) {
            if (fl) {
                std::memcpy(&out[i][c], p + 4 * c, 4);
            } else if (e.componentType == 5121) {
                out[i][c] = float(static_cast<unsigned char>(p[c])) / 255.0f;
            } else {
                std::uint16_t u = 0;
                std::memcpy(&u, p + 2 * c, 2);
                out[i][c] = float(u) / 65535.0f;
            }
        }
        if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y))
            throw SceneError(name_ + ": " + key + "[" + std::to_string(i) +
                             "] is not finite (NaN or infinity)");
    }
    return out;
}

std::vector<glm::vec3> GltfData::positions(std::size_t a, const std::string& key) {
    const Elements e = elements(a, key);
    if (e.type != "VEC3" || e.componentType != 5126)
        throw SceneError(name_ + ": " + key + ": positions must be VEC3 of FLOAT");
    std::vector<glm::vec3> out(e.count);
    for (std::size_t i = 0; i < e.count; ++i)
        std::memcpy(&out[i], e.bytes.data() + i * e.stride, 12);
    return out;
}

std::string GltfData::image(std::size_t i, std::string& name) {
    const Json& image = json_.at("images").at(i);
    const std::string key = "images[" + std::to_string(i) + "]";
    if (image.contains("bufferView")) {
        name = name_ + ": " + key;
        return std::string(view(image["bufferView"].get<std::size_t>()));
    }
    const std::string uri = image.at("uri").get<std::string>();
    if (uri.rfind("data:", 0) == 0) {
        name = name_ + ": " + key;
        return decodeDataUri(uri, name + ".uri");
    }
    const fs::path path =
        resolveReference(file_, *percentDecoded(uri), "image", name_ + ": " + key + ".uri");
    name = path.string();
    return readInputFile(path, "image file");
}

}  // namespace oitref
