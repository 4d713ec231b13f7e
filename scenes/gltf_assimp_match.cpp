// Matching Assimp's meshes and materials to a glTF document's (gltf_assimp_match.h).
#include "gltf_assimp_match.h"

#include "gltf_data.h"

#include <glm/glm.hpp>

namespace oitref {

namespace {

// The document's meshes in the order Assimp 5.2's glTF reader retrieves them (glTF2Asset.inl:
// Asset::Load reads the default scene, then every skin, then every animation; Node::Read
// retrieves the children before the node's mesh; each object is read once).
std::vector<std::size_t> retrievalOrder(const Json& g) {
    const Json none = Json::array();
    const Json& nodes = g.contains("nodes") ? g["nodes"] : none;
    std::vector<bool> nodeSeen(nodes.size(), false);
    std::vector<bool> meshSeen(g.value("meshes", none).size(), false);
    std::vector<std::size_t> order;
    const auto node = [&](auto& self, const Json& index) -> void {
        if (!index.is_number_unsigned() || index.get<std::size_t>() >= nodes.size()) return;
        const std::size_t i = index.get<std::size_t>();
        if (nodeSeen[i]) return;
        nodeSeen[i] = true;
        for (const Json& c : nodes[i].value("children", none)) self(self, c);
        if (const auto m = nodes[i].find("mesh"); m != nodes[i].end() && m->is_number_unsigned() &&
                                                  m->get<std::size_t>() < meshSeen.size() &&
                                                  !meshSeen[m->get<std::size_t>()]) {
            meshSeen[m->get<std::size_t>()] = true;
            order.push_back(m->get<std::size_t>());
        }
    };
    const Json& scenes = g.contains("scenes") ? g["scenes"] : none;
    const std::size_t scene = g.value("scene", std::size_t(0));
    if (scene < scenes.size())
        for (const Json& n : scenes[scene].value("nodes", none)) node(node, n);
    for (const Json& skin : g.value("skins", none))
        for (const Json& joint : skin.value("joints", none)) node(node, joint);
    for (const Json& animation : g.value("animations", none))
        for (const Json& channel : animation.value("channels", none))
            if (channel.contains("target") && channel["target"].contains("node"))
                node(node, channel["target"]["node"]);
    return order;
}

}  // namespace

std::optional<GltfMatch> matchAssimp(const aiScene& ai, const Json& g, GltfData& data,
                                     std::string& why) {
    GltfMatch match;
    for (const std::size_t m : retrievalOrder(g)) {
        const Json& primitives = g["meshes"][m]["primitives"];
        for (std::size_t p = 0; p < primitives.size(); ++p)
            match.meshes.push_back(
                {m, p, "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]"});
    }
    if (match.meshes.size() != ai.mNumMeshes) {
        why = "Assimp made " + std::to_string(ai.mNumMeshes) + " meshes of " +
              std::to_string(match.meshes.size()) + " primitives";
        return std::nullopt;
    }
    match.materials.assign(ai.mNumMaterials, std::nullopt);
    std::vector<bool> assigned(ai.mNumMaterials, false);
    for (unsigned k = 0; k < ai.mNumMeshes; ++k) {
        const aiMesh& mesh = *ai.mMeshes[k];
        const GltfMatch::Primitive& at = match.meshes[k];
        const Json& primitive = g["meshes"][at.mesh]["primitives"][at.primitive];
        const Json& attributes = primitive.at("attributes");
        const std::vector<glm::vec3> positions = data.positions(
            attributes.at("POSITION").get<std::size_t>(), at.key + ".attributes.POSITION");
        bool same = positions.size() == mesh.mNumVertices;
        for (std::size_t v = 0; same && v < positions.size(); ++v)
            same = positions[v] ==
                   glm::vec3(mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z);
        // Float coordinates only: Assimp 5.2 does not normalize integer ones (its copy of a
        // normalized UNSIGNED_SHORT set holds neither c / 65535 nor 1 minus it).
        const bool floatUvs = attributes.contains("TEXCOORD_0") &&
                              g["accessors"]
                                      .at(attributes["TEXCOORD_0"].get<std::size_t>())
                                      .value("componentType", 0) == 5126;
        if (same && floatUvs && mesh.mTextureCoords[0]) {
            const std::vector<glm::vec2> uvs = data.texcoords(
                attributes["TEXCOORD_0"].get<std::size_t>(), at.key + ".attributes.TEXCOORD_0");
            for (std::size_t v = 0; same && v < uvs.size(); ++v)
                same = uvs[v].x == mesh.mTextureCoords[0][v].x &&
                       1.0f - uvs[v].y == mesh.mTextureCoords[0][v].y;
        }
        if (!same) {
            why = "Assimp's mesh " + std::to_string(k) + " does not hold the vertices of " +
                  at.key + ", the one it was expected to be";
            return std::nullopt;
        }
        const std::optional<std::size_t> material =
            primitive.contains("material") ? std::optional(primitive["material"].get<std::size_t>())
                                           : std::nullopt;
        const unsigned index = mesh.mMaterialIndex;
        if (index >= ai.mNumMaterials || (assigned[index] && match.materials[index] != material)) {
            why =
                "Assimp's material " + std::to_string(index) + " stands for two of the document's";
            return std::nullopt;
        }
        assigned[index] = true;
        match.materials[index] = material;
    }
    return match;
}

}  // namespace oitref
