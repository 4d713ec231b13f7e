// `oitref export` (export_command.h): the scene loaded and checked, its glTF document, buffer
// and frame description written into staged output.
#include "export_command.h"

#include "image_io.h"
#include "printf.h"
#include "render_command.h"
#include "staged_output.h"

#include "scenes/gltf_writer.h"
#include "scenes/scene_loader.h"

#include <ostream>

namespace oitref {

int runExport(const ExportCommandOptions& o, std::ostream& out, std::ostream& err) {
    Scene scene = loadScene(o.scene);
    for (const std::string& w : scene.warnings) err << "oitref: warning: " << w << "\n";
    applyResolution(o.width, o.height, scene);
    if (o.frame < 0 || o.frame >= scene.frameCount())
        throw InputError(strprintf("--frame %d is outside 0..%d (the scene's frames)", o.frame,
                                   scene.frameCount() - 1));
    const std::vector<Draw> draws = scene.draws();
    try {
        validateFrameInput(frameInput(scene, o.frame, draws));
    } catch (const std::invalid_argument& e) {
        throw InputError(o.scene + ": " + e.what());
    }
    const GltfDocument doc = exportGltf(scene, o.frame, "scene.bin");
    std::optional<StagedOutput> staged;
    try {
        staged.emplace(o.out);
    } catch (const std::invalid_argument& e) {
        throw InputError(std::string("--out: ") + e.what());
    }
    writeTextFile(staged->path("scene.gltf"), doc.gltf.dump(1) + "\n");
    writeTextFile(staged->path("scene.bin"),
                  std::string(reinterpret_cast<const char*>(doc.bin.data()), doc.bin.size()));
    writeTextFile(staged->path("frame.json"), doc.frame.dump(2) + "\n");
    staged->commit();
    out << strprintf("exported %s frame %d (%zu draws, %dx%d) to %s: scene.gltf, scene.bin, "
                     "frame.json\n",
                     o.scene.c_str(), o.frame, scene.objects.size(), scene.camera.width,
                     scene.camera.height, staged->destination().c_str());
    return 0;
}

}  // namespace oitref
