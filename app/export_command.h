// `oitref export`: one frame of a scene for a GPU program (docs/interop.md "Export"): the scene
// as glTF 2.0 (scene.gltf and scene.bin) and the frame's exact description (frame.json), written
// atomically into --out.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace oitref {

struct ExportCommandOptions {
    std::string scene = "planes";
    std::filesystem::path out = "out/export";
    std::optional<int> width, height;
    int frame = 0;  // of the scene's camera path
};

// Exit code 0; throws InputError or SceneError on bad input, before anything is written.
int runExport(const ExportCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace oitref
