// Imports mesh files through Assimp into one flattened triangle mesh, refusing what Assimp
// cannot read or reads only in part.
#include "mesh_import.h"

#include "mesh_check.h"
#include "mesh_header.h"
#include "scene.h"

#include <assimp/DefaultLogger.hpp>
#include <assimp/Importer.hpp>
#include <assimp/LogStream.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_inverse.hpp>

#include <cmath>
#include <mutex>

namespace oitref {

namespace {

glm::mat4 toGlm(const aiMatrix4x4& m) {
    // aiMatrix4x4 is row-major (a1..a4 is the first row); glm is column-major.
    return {m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2,
            m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4};
}

struct Flattener {
    const aiScene& scene;
    Mesh out;
    bool anyUvs = false;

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
            out.uvs.push_back({t.x, t.y});
            anyUvs = anyUvs || m.mTextureCoords[0] != nullptr;
        }
        for (unsigned f = 0; f < m.mNumFaces; ++f) {
            const aiFace& face = m.mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
        }
    }
};

// Assimp reports some repairs only as log warnings: glTF faces with out-of-range indices are
// "dropped" (IndexOutOfRange.gltf imports with one triangle fewer and no error). A scene that
// silently misses triangles is bad input, so those warnings are collected and become errors.
// The logger is process-wide: it is installed only while no one else has one, and imports are
// serialised while it is.
class DroppedDataLog : public Assimp::LogStream {
public:
    DroppedDataLog() : owner_(Assimp::DefaultLogger::isNullLogger()) {
        if (!owner_) return;
        Assimp::DefaultLogger::create(nullptr, Assimp::Logger::NORMAL, 0);
        Assimp::DefaultLogger::get()->attachStream(this, Assimp::Logger::Warn);
    }
    ~DroppedDataLog() override {
        if (owner_) {
            Assimp::DefaultLogger::get()->detachStream(this, Assimp::Logger::Warn);
            Assimp::DefaultLogger::kill();
        }
    }
    DroppedDataLog(const DroppedDataLog&) = delete;
    DroppedDataLog& operator=(const DroppedDataLog&) = delete;

    void write(const char* message) override {
        if (std::string_view(message).find("dropped") != std::string_view::npos)
            dropped_ += message;
    }
    const std::string& dropped() const { return dropped_; }

private:
    bool owner_;
    std::string dropped_;
};

std::mutex importMutex;

// Refuses a file whose positions or normals are not finite, naming the first one.
void checkFinite(const aiScene& scene, const std::string& name) {
    for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
        const aiMesh& mesh = *scene.mMeshes[m];
        for (const auto& [values, what] :
             {std::pair{mesh.mVertices, "position"}, std::pair{mesh.mNormals, "normal"}}) {
            if (!values) continue;
            for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                if (!std::isfinite(values[v].x) || !std::isfinite(values[v].y) ||
                    !std::isfinite(values[v].z))
                    throw SceneError(name + ": mesh " + std::to_string(m) + ": " + what + " " +
                                     std::to_string(v) + " is not finite (NaN or infinity)");
        }
    }
}

}  // namespace

Mesh importMesh(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
        throw SceneError(name + ": mesh file not found");
    checkMeshHeader(file, name);
    const std::lock_guard lock(importMutex);
    DroppedDataLog log;
    Assimp::Importer importer;
    // Read as the file has it, check its numbers, then triangulate and drop points/lines so
    // that every face left has three indices, and generate normals only where the file has
    // none. The check comes first because aiProcess_JoinIdenticalVertices merges a NaN vertex
    // into another one (NaN compares equal to nothing, so it matches by accident), which would
    // turn it into a degenerate triangle instead of an error. aiProcess_FindInvalidData is left
    // out on purpose: it would silently repair NaN/infinite data that we report.
    const aiScene* scene = importer.ReadFile(name, aiProcess_ValidateDataStructure);
    if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
        throw SceneError(name + ": Assimp cannot import the file: " + importer.GetErrorString());
    checkFinite(*scene, name);
    scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                         aiProcess_SortByPType | aiProcess_GenSmoothNormals |
                                         aiProcess_ValidateDataStructure);
    if (!scene)
        throw SceneError(name + ": Assimp cannot import the file: " + importer.GetErrorString());
    if (!log.dropped().empty()) {
        std::string message = log.dropped();
        while (!message.empty() && message.back() == '\n') message.pop_back();
        throw SceneError(name + ": Assimp dropped part of the file: " + message);
    }
    Flattener flat{*scene, {}};
    flat.node(*scene->mRootNode, glm::mat4(1.0f));
    if (!flat.anyUvs) flat.out.uvs.clear();
    checkMesh(flat.out, name);
    return std::move(flat.out);
}

}  // namespace oitref
