// One frame of a scene as glTF 2.0 (docs/interop.md "Export"): a node per draw in draw order with
// its exact world-from-object matrix and mesh (positions, normals and uvs where the mesh has
// them, indices in primitive order), materials with base colour, alpha, alphaMode and
// doubleSided (KHR_materials_unlit for unlit ones) and their base-colour textures (8-bit sRGB
// images written as PNG, glTF's samplers, KHR_texture_transform), the camera where glTF can express
// its projection (a perspective or orthographic one along -Z; never the identity), the lights
// (KHR_lights_punctual), and the frame's exact description (frame_description.h) in
// extras.oitref, from which importing the file restores the frame bit for bit.
#pragma once

#include "json_reader.h"
#include "scene.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace oitref {

// A texture level to write beside the document as an 8-bit RGBA PNG of its codes.
struct ExportedImage {
    std::string name;
    std::shared_ptr<const Texture> texture;
    int level = 0;
};

struct GltfDocument {
    Json gltf;                          // the .gltf JSON
    std::vector<std::uint8_t> bin;      // its one buffer, named by `binName`
    Json frame;                         // the frame description, also in gltf.extras.oitref
    std::vector<ExportedImage> images;  // texture-T.png (level 0) and texture-T-levelL.png
};

GltfDocument exportGltf(const Scene& scene, int frame, const std::string& binName);

}  // namespace oitref
