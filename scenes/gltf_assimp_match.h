// Which of a glTF document's primitives and materials each of Assimp's meshes and materials
// was made from. Assimp 5.2 numbers them in the order its glTF reader first reaches them (the
// default scene's nodes depth first, a node's children before its own mesh, then the skins'
// joints and the animations' targets), not the document's: the match predicts that order and
// then checks every mesh against its primitive, bit for bit (positions, first texture
// coordinates as Assimp flips them where they are floats, one document material per Assimp
// material). A document
// whose meshes do not check out is read without its textures, with the reason.
#pragma once

#include "json_reader.h"

#include <assimp/scene.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace oitref {

class GltfData;

struct GltfMatch {
    struct Primitive {
        std::size_t mesh = 0, primitive = 0;
        std::string key;  // "meshes[m].primitives[p]"
    };
    std::vector<Primitive> meshes;  // for each of Assimp's meshes
    // For each of Assimp's materials, the document's (nullopt: Assimp's default material, or
    // one no mesh uses).
    std::vector<std::optional<std::size_t>> materials;
};

// The match, or nothing and in `why` what did not agree. Throws SceneError for positions or
// texture coordinates the specification does not allow (gltf_data.h).
std::optional<GltfMatch> matchAssimp(const aiScene& ai, const Json& document, GltfData& data,
                                     std::string& why);

}  // namespace oitref
