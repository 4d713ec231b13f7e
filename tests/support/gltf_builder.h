// Small glTF 2.0 files built in code, for the tests that break the loader on purpose: a unit
// quad (its buffer a file, a data URI, or a GLB's BIN chunk) and GLB containers whose lengths
// the test chooses.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace oitref::test {

// The quad's buffer: four positions (48 bytes) and six 16-bit indices (12 bytes).
std::string quadBytes();

// Standard base64, padded.
std::string base64(const std::string& bytes);

// The quad as a glTF document whose one buffer has `uri` (none: a GLB's BIN chunk), drawn by
// node 0 of scene 0 with a blended material.
nlohmann::ordered_json quadGltf(const std::optional<std::string>& uri);

// Makes `quad` (quadGltf's) textured: its primitive takes material 0, whose base colour is
// texture 0 of image `image` (an images[] entry) with `sampler` (a samplers[] entry, none if
// null), and TEXCOORD_0 from a second buffer, a data URI holding kQuadUvs.
void makeTextured(nlohmann::ordered_json& quad, const nlohmann::ordered_json& image,
                  const nlohmann::ordered_json& sampler = nullptr);
// The textured quad's coordinates, one per corner: values below 0.5 that 1 - (1 - v) in float
// does not give back (what Assimp's flipped copy holds).
inline constexpr float kQuadUvs[8] = {0.1f, 0.3f, 0.7f, 0.3f, 0.7f, 0.05f, 0.1f, 0.05f};

// A 1x1 RGBA PNG, one grey texel at alpha 128 (written by Python's zlib), in base64.
inline constexpr const char* kOneTexelPngBase64 =
    "iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAAC0lEQVR4nGNoAAIABQUCAaxTIjoAAAAASUVORK5CYII=";

// A GLB container of `json` and `bin` (no BIN chunk when empty), each chunk padded to 4 bytes,
// its header's length the file's unless `length` says otherwise.
std::string glbContainer(const nlohmann::ordered_json& json, const std::string& bin,
                         std::optional<std::uint32_t> length = std::nullopt);

// A little-endian 32-bit word, as GLB stores lengths.
std::string u32(std::uint32_t v);

}  // namespace oitref::test
