// The bytes a glTF 2.0 document's buffers, buffer views, accessors and images hold (glTF 2.0
// specification, "Buffers and Buffer Views", "Accessors", "Images"), read from the document
// itself: the BIN chunk of a GLB, base64 data URIs, and files beside it, held to the rule of
// scenes/input_file.h. For a document that passed checkGltfFile (gltf_file.h), which has checked
// every index, length and URI read here.
#pragma once

#include "gltf_file.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

// A base64 data URI's payload ("data:[type];base64,DATA"), decoded (RFC 4648 section 4).
// Throws SceneError "WHERE: ..." for one that is not base64.
std::string decodeDataUri(std::string_view uri, const std::string& where);

class GltfData {
public:
    // Keeps a copy of the BIN chunk of a document with a base-colour texture (Assimp takes its
    // bytes).
    GltfData(const GltfFile& document, const std::filesystem::path& file);

    // The bytes of bufferViews[view], within its buffer.
    std::string_view view(std::size_t view);
    // accessors[accessor] as texture coordinates (glTF 2.0 "Meshes": TEXCOORD_n is VEC2 of
    // FLOAT, or of normalized UNSIGNED_BYTE or UNSIGNED_SHORT, converted as "Accessors" says:
    // c / 255, c / 65535, in float). Throws SceneError naming `key` for another type or a
    // coordinate that is not finite.
    std::vector<glm::vec2> texcoords(std::size_t accessor, const std::string& key);
    // accessors[accessor] as positions (VEC3 of FLOAT), every element.
    std::vector<glm::vec3> positions(std::size_t accessor, const std::string& key);
    // The encoded bytes of images[image] (a PNG or JPEG file's content), and in `name` what
    // messages call it: the file's path, or "FILE: images[i]" for one inside the document.
    std::string image(std::size_t image, std::string& name);

private:
    std::string_view buffer(std::size_t buffer);
    // The elements of an accessor: its bytes, each `element` long, `stride` apart.
    struct Elements {
        std::string_view bytes;
        std::size_t count = 0, stride = 0;
        std::uint64_t componentType = 0;
        bool normalized = false;
        std::string type;
    };
    Elements elements(std::size_t accessor, const std::string& key);

    const Json& json_;
    std::string bin_;
    std::filesystem::path file_;
    std::string name_;
    std::map<std::size_t, std::string> buffers_;  // decoded data URIs and files, by index
    std::string zeros_;                           // an accessor without a buffer view
};

}  // namespace oitref
