// The exact state of one frame of a scene as JSON (docs/interop.md "frame.json"): viewport,
// the pipeline's conventions, camera matrices, every draw in order with its clip-from-object
// matrix, materials with every parameter of their model and alpha program, lights, background.
// It is what a GPU program needs to reproduce oitref's frame, and what an exported glTF carries
// in extras.oitref, so that importing the glTF gives the frame back bit for bit.
#pragma once

#include "json_reader.h"
#include "scene.h"
#include "texture_file.h"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace oitref {

// A float vector or matrix (column-major, 16 numbers) as JSON doubles: read back as floats,
// the same floats.
template <int N> Json vectorJson(const glm::vec<N, float>& v) {
    Json a = Json::array();
    for (int i = 0; i < N; ++i) a.push_back(double(v[i]));
    return a;
}
Json matrixJson(const glm::mat4& m);

// The files an export writes a texture's levels into: level 0 first, then every level of its
// chain (the box filter's, docs/pipeline.md "Texture sampling"), so that a GPU program can
// upload the exact chain.
using TextureFileNames = std::map<const Texture*, std::vector<std::string>>;

// The description of frame `frame` of `scene`. `meshOfDraw[i]` is the index the exported glTF
// gives draw i's mesh (equal meshes share one); a material whose textures have names in
// `textures` describes them (`base_color_texture`, `emissive_texture`,
// `metallic_roughness_texture`: `levels`, `encoding`, `tex_coord`, `sampler`, `transform`),
// one without (a material no draw uses) its factors alone.
Json describeFrame(const Scene& scene, int frame, const std::vector<std::size_t>& meshOfDraw,
                   const TextureFileNames& textures);

// Reads a described texture's level 0 (`image`, a file name as the description gives it) in
// `encoding`: with `mipmaps`, its full chain built again. Throws SceneError.
using DescribedTextureReader = std::function<std::shared_ptr<const Texture>(
    const JsonReader& image, bool mipmaps, TextureEncoding encoding)>;

// Applies a description read back (an exported glTF's extras.oitref) to `scene`, whose meshes
// and objects are those of the glTF in draw order: the camera becomes the exact matrices, the
// materials, lights, background, object names and ids those described, the textures read with
// `textures`. Throws SceneError naming the key when the description is malformed or does not
// match the scene's draws.
void applyFrameDescription(JsonReader r, Scene& scene, const DescribedTextureReader& textures);

}  // namespace oitref
