// Imports mesh files through Assimp (assimp_file.h) into one flattened triangle mesh.
#include "mesh_import.h"

#include "assimp_file.h"
#include "assimp_glm.h"
#include "gltf_file.h"
#include "gltf_scene.h"
#include "input_file.h"
#include "mesh_check.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_inverse.hpp>

namespace oitref {

namespace {

struct Flattener {
    const aiScene& scene;
    Mesh out;
    bool anyUvs = false, anyUvs1 = false;

    void node(const aiNode& n, const glm::mat4& parentFromNode) {
        const glm::mat4 fileFromNode = parentFromNode * toGlm(n.mTransformation);
        const glm::mat3 normalFromNode = glm::inverseTranspose(glm::mat3(fileFromNode));
        for (unsigned i = 0; i < n.mNumMeshes; ++i)
            mesh(*scene.mMeshes[n.mMeshes[i]], fileFromNode, normalFromNode);
        for (unsigned i = 0; i < n.mNumChildren; ++i) node(*n.mChildren[i], fileFromNode);
    }

    void mesh(const aiMesh& m, const glm::mat4& fileFromNode, const glm::mat3& normalFromNode) {
        if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) return;
        const auto base = std::uint32_t(out.positions.size());
        for (unsigned v = 0; v < m.mNumVertices; ++v) {
            const aiVector3D& p = m.mVertices[v];
            out.positions.push_back(glm::vec3(fileFromNode * glm::vec4(p.x, p.y, p.z, 1.0f)));
            const aiVector3D n = m.mNormals ? m.mNormals[v] : aiVector3D(0.0f, 0.0f, 1.0f);
            // Renormalised because node transforms may scale; a zero normal stays zero (and is
            // then not a NaN for checkMesh to report).
            const glm::vec3 nf = normalFromNode * glm::vec3(n.x, n.y, n.z);
            const float len = glm::length(nf);
            out.normals.push_back(len > 0.0f ? nf / len : nf);
            const aiVector3D t = m.mTextureCoords[0] ? m.mTextureCoords[0][v] : aiVector3D();
            const aiVector3D t1 = m.mTextureCoords[1] ? m.mTextureCoords[1][v] : aiVector3D();
            out.uvs.push_back({t.x, t.y});
            out.uvs1.push_back({t1.x, t1.y});
            anyUvs = anyUvs || m.mTextureCoords[0] != nullptr;
            anyUvs1 = anyUvs1 || m.mTextureCoords[1] != nullptr;
        }
        for (unsigned f = 0; f < m.mNumFaces; ++f) {
            const aiFace& face = m.mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
        }
    }
};

}  // namespace

Mesh importMesh(const std::filesystem::path& file, MeshFormats formats) {
    std::string bytes = readInputFile(file, "mesh file");
    // A glTF mesh file gets the checks a glTF scene gets before Assimp recurses through it.
    FileNames names = FileNames::Paths;
    if (isGltfPath(file.string()) || looksLikeGltf(bytes)) {
        GltfFile gltf = parseGltfFile(std::move(bytes), file.string());
        checkGltfFile(gltf, file);
        bytes = std::move(gltf.bytes);
        names = FileNames::Uris;
    }
    // Triangulated, points and lines dropped so that every face left has three indices, and
    // normals generated only where the file has none.
    const AssimpFile read(file, std::move(bytes),
                          aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                              aiProcess_SortByPType | aiProcess_GenSmoothNormals |
                              aiProcess_ValidateDataStructure,
                          names, formats);
    Flattener flat{read.scene(), {}};
    flat.node(*read.scene().mRootNode, glm::mat4(1.0f));
    if (!flat.anyUvs) flat.out.uvs.clear();
    if (!flat.anyUvs1) flat.out.uvs1.clear();
    checkMesh(flat.out, read.name());
    return std::move(flat.out);
}

}  // namespace oitref
