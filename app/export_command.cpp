// `oitref export` (export_command.h): the scene loaded and checked, its glTF document, buffer,
// frame description and texture levels written into staged output.
#include "export_command.h"

#include "atomic_file.h"
#include "command_common.h"
#include "oiio_write.h"
#include "printf.h"
#include "staged_output.h"

#include "scenes/gltf_writer.h"

#include <ostream>

namespace oitref {

int runExport(const ExportCommandOptions& o, std::ostream& out, std::ostream& err) {
    const PreparedScene prepared(loadCommandScene(o.scene, err, "oitref: warning: "), o.scene,
                                 {.width = o.width,
                                  .height = o.height,
                                  .first = o.frame,
                                  .firstFlag = "--frame",
                                  .count = 1,
                                  .allFrames = false});
    const Scene& scene = prepared.scene;
    const GltfDocument doc = exportGltf(scene, o.frame, "scene.bin");
    std::optional<StagedOutput> staged;
    openStagedOutput(staged, o.out);
    writeTextFile(staged->path("scene.gltf"), doc.gltf.dump(1) + "\n");
    writeTextFile(staged->path("scene.bin"),
                  std::string(reinterpret_cast<const char*>(doc.bin.data()), doc.bin.size()));
    writeTextFile(staged->path("frame.json"), doc.frame.dump(2) + "\n");
    // Each texture level's 8-bit codes as they are: an RGBA PNG, straight alpha.
    for (const ExportedImage& image : doc.images) {
        const Texture& t = *image.texture;
        OIIO::ImageSpec spec(t.width(image.level), t.height(image.level), 4, OIIO::TypeDesc::UINT8);
        spec.attribute("oiio:UnassociatedAlpha", 1);
        writeOiio(staged->path(image.name), spec, OIIO::TypeDesc::UINT8,
                  t.codes(image.level).data());
    }
    staged->commit();
    const std::size_t levels = doc.images.size();
    out << strprintf(
        "exported %s frame %d (%zu draws, %dx%d) to %s: scene.gltf, scene.bin, "
        "frame.json%s\n",
        o.scene.c_str(), o.frame, scene.objects.size(), scene.camera.width, scene.camera.height,
        staged->destination().c_str(),
        levels == 0 ? "" : strprintf(", %zu texture level PNGs (texture-*.png)", levels).c_str());
    return 0;
}

}  // namespace oitref
