// Resolving a scene spec to a file, a built-in or a catalogue scene, the scene listing, and where
// the scene directory is (scene_loader.h).
#include "scene_loader.h"

#include "builtin_scenes.h"
#include "gltf_scene.h"
#include "scene_file.h"
#include "scene_parameters.h"

#include <algorithm>
#include <cstdlib>

namespace oitref {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> sceneFiles() {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(sceneDirectory(), ec))
        if (e.is_regular_file() && e.path().extension() == ".json") files.push_back(e.path());
    std::sort(files.begin(), files.end(),
              [](const fs::path& a, const fs::path& b) { return a.stem() < b.stem(); });
    return files;
}

std::string knownScenes() {
    std::string names;
    for (const SceneListing& s : listScenes()) names += (names.empty() ? "" : ", ") + s.name;
    return names;
}

}  // namespace

bool namesSceneFile(std::string_view name) {
    return name.find('/') != std::string_view::npos || name.ends_with(".json") || isGltfPath(name);
}

Scene loadSceneFile(const fs::path& file,
                    const std::vector<std::pair<std::string, std::string>>& parameters) {
    if (isGltfPath(file.string())) return loadGltfScene(file, parameters);
    std::error_code ec;
    const bool own = fs::equivalent(file.has_parent_path() ? file.parent_path() : fs::path("."),
                                    sceneDirectory(), ec);
    return readSceneFile(file, parameters,
                         own ? MeshReferences::Anywhere : MeshReferences::Contained);
}

namespace {

Scene loadUnchecked(std::string_view spec) {
    std::error_code ec;
    // A file path may itself hold ':', so try the whole spec, then each ':' from the right as
    // the start of the parameters; a bare name (`planes`) is never taken for a file in the
    // current folder.
    if (namesSceneFile(spec)) {
        if (fs::is_regular_file(fs::path(spec), ec)) return loadSceneFile(fs::path(spec));
        for (std::size_t colon = spec.rfind(':'); colon != std::string_view::npos && colon > 0;
             colon = spec.rfind(':', colon - 1)) {
            const fs::path file(spec.substr(0, colon));
            if (namesSceneFile(spec.substr(0, colon)) && fs::is_regular_file(file, ec))
                return loadSceneFile(
                    file, splitSceneSpec("file:" + std::string(spec.substr(colon + 1))).second);
        }
    }
    auto [name, overrides] = splitSceneSpec(spec);
    if (namesSceneFile(name)) return loadSceneFile(fs::path(name), overrides);
    if (const BuiltinScene* builtin = findBuiltinScene(name)) {
        const Json values = resolveParameters(builtin->defaults(), overrides, name);
        JsonReader reader(values, "", name);
        Scene scene = builtin->build(reader);
        scene.source = std::string(spec);
        return scene;
    }
    const fs::path file = sceneDirectory() / (name + ".json");
    if (!name.empty() && fs::is_regular_file(file, ec)) return loadSceneFile(file, overrides);
    throw SceneError("unknown scene '" + name + "' (not a file; scenes: " + knownScenes() +
                     "; scene directory " + sceneDirectory().string() + ")");
}

}  // namespace

Scene loadScene(std::string_view spec) {
    Scene scene = loadUnchecked(spec);
    checkSceneGeometry(scene, std::string(spec));
    checkSceneRadiance(scene, std::string(spec));
    return scene;
}

std::vector<SceneListing> listScenes() {
    std::vector<SceneListing> out;
    for (const BuiltinScene& s : builtinScenes())
        out.push_back({std::string(s.name), std::string(s.summary)});
    for (const fs::path& file : sceneFiles())
        if (!findBuiltinScene(file.stem().string()))
            out.push_back({file.stem().string(), readSceneSummary(file)});
    return out;
}

fs::path sceneDirectory() {
    if (const char* env = std::getenv("OITREF_SCENE_DIR"); env && *env) return env;
    // The source tree first: a binary built there must not pick up an older installed copy.
    std::error_code ec;
    if (fs::is_directory(OITREF_SOURCE_SCENE_DIR, ec)) return OITREF_SOURCE_SCENE_DIR;
    return OITREF_INSTALL_SCENE_DIR;
}

}  // namespace oitref
