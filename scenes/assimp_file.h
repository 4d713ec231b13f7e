// A file read through Assimp with oitref's checks: its header sanity-checked, its positions and
// normals finite, nothing dropped in silence (Assimp's "dropped" warnings become errors), then
// post-processed. Every Assimp read of oitref goes through here (mesh_import.cpp, gltf_scene.cpp).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

struct aiScene;

namespace oitref {

class AssimpFile {
public:
    // Reads `file` and applies `postProcessing` (aiPostProcessSteps flags) after the checks.
    // Throws SceneError naming the file when it is missing, Assimp fails or drops data, or a
    // position or normal is not finite. Imports are serialised: Assimp's logger is global.
    AssimpFile(const std::filesystem::path& file, unsigned postProcessing);
    ~AssimpFile();
    AssimpFile(const AssimpFile&) = delete;
    AssimpFile& operator=(const AssimpFile&) = delete;

    const aiScene& scene() const { return *scene_; }
    const std::string& name() const { return name_; }

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    const aiScene* scene_ = nullptr;
    std::string name_;
};

}  // namespace oitref
