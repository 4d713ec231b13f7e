// The exported-frame workload: reads frame.json, scene.gltf and scene.bin and the texture
// level PNGs of an `oitref export`, uploads them, and draws the frame into per-pixel linked
// lists of float nodes whose resolve sorts by oitref's surface order (window depth, draw
// index, primitive index) and composites front to back over the background.
#include "gl_frame.h"
#include "gl_util.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace oitref::peer {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& what) {
    throw std::runtime_error(what);
}

json readJson(const fs::path& file) {
    std::ifstream in(file);
    if (!in) fail(file.string() + ": cannot be read");
    try {
        return json::parse(in);
    } catch (const json::exception& e) {
        fail(file.string() + ": " + e.what());
    }
}

std::vector<unsigned char> readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(file.string() + ": cannot be read");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A member that must be there, with the key named when it is not or has another type.
template <class T> T get(const json& object, const std::string& key, const std::string& where) {
    if (!object.is_object() || !object.contains(key)) fail(where + ": no '" + key + "'");
    try {
        return object.at(key).get<T>();
    } catch (const json::exception&) {
        fail(where + ": '" + key + "' has the wrong type");
    }
}

// One triangle list of the glTF, as the draw uploads it: position (3 floats), the two texture
// coordinate sets (2 floats each; zeros where the mesh has none), 32-bit indices.
struct MeshData {
    std::vector<float> vertices;  // 7 floats per vertex
    std::vector<std::uint32_t> indices;
};

// The bytes of accessor `index`, which must be of `componentType` and `type` (elements of
// `elementBytes`), tightly packed, within its view and the buffer: the first byte and the count.
std::pair<const unsigned char*, std::size_t>
accessor(const json& gltf, const std::vector<unsigned char>& bin, int index, int componentType,
         const std::string& type, std::size_t elementBytes) {
    const std::string where = "scene.gltf accessor " + std::to_string(index);
    const json& accessors = gltf.at("accessors");
    if (index < 0 || std::size_t(index) >= accessors.size()) fail(where + ": out of range");
    const json& a = accessors[std::size_t(index)];
    if (get<int>(a, "componentType", where) != componentType)
        fail(where + ": not of component type " + std::to_string(componentType));
    if (get<std::string>(a, "type", where) != type) fail(where + ": not " + type);
    const auto count = get<std::size_t>(a, "count", where);
    const json& views = gltf.at("bufferViews");
    const auto v = get<std::size_t>(a, "bufferView", where);
    if (v >= views.size()) fail(where + ": its view is out of range");
    const json& view = views[v];
    if (view.contains("byteStride")) fail(where + ": interleaved views are not read");
    const auto inView = a.value("byteOffset", std::size_t(0));
    const auto viewLength = get<std::size_t>(view, "byteLength", where);
    const auto viewOffset = view.value("byteOffset", std::size_t(0));
    if (inView > viewLength || count > (viewLength - inView) / elementBytes ||
        viewOffset > bin.size() || inView > bin.size() - viewOffset ||
        count > (bin.size() - viewOffset - inView) / elementBytes)
        fail(where + ": beyond its view or its buffer");
    return {bin.data() + viewOffset + inView, count};
}

// A FLOAT accessor of VEC2 or VEC3.
std::vector<float> floats(const json& gltf, const std::vector<unsigned char>& bin, int index,
                          int components) {
    const auto [bytes, count] = accessor(gltf, bin, index, 5126, components == 2 ? "VEC2" : "VEC3",
                                         std::size_t(components) * 4);
    std::vector<float> out(count * std::size_t(components));
    std::memcpy(out.data(), bytes, out.size() * 4);
    return out;
}

// An UNSIGNED_INT SCALAR accessor: indices.
std::vector<std::uint32_t> indices(const json& gltf, const std::vector<unsigned char>& bin,
                                   int index) {
    const auto [bytes, count] = accessor(gltf, bin, index, 5125, "SCALAR", 4);
    std::vector<std::uint32_t> out(count);
    std::memcpy(out.data(), bytes, count * 4);
    return out;
}

MeshData mesh(const json& gltf, const std::vector<unsigned char>& bin, int meshIndex) {
    const std::string where = "scene.gltf mesh " + std::to_string(meshIndex);
    const json& meshes = gltf.at("meshes");
    if (meshIndex < 0 || std::size_t(meshIndex) >= meshes.size()) fail(where + ": out of range");
    const json& primitives = meshes[std::size_t(meshIndex)].at("primitives");
    if (primitives.size() != 1) fail(where + ": one primitive expected (oitref export writes one)");
    const json& p = primitives[0];
    if (p.value("mode", 4) != 4) fail(where + ": not triangles");
    const json& attributes = p.at("attributes");
    const std::vector<float> positions =
        floats(gltf, bin, get<int>(attributes, "POSITION", where), 3);
    const std::size_t n = positions.size() / 3;
    std::array<std::vector<float>, 2> uvs;
    for (int set = 0; set < 2; ++set) {
        const std::string key = "TEXCOORD_" + std::to_string(set);
        uvs[std::size_t(set)] = attributes.contains(key)
                                    ? floats(gltf, bin, get<int>(attributes, key, where), 2)
                                    : std::vector<float>(n * 2, 0.0f);
        if (uvs[std::size_t(set)].size() != n * 2) fail(where + ": " + key + " count differs");
    }
    MeshData m;
    for (std::size_t v = 0; v < n; ++v)
        m.vertices.insert(m.vertices.end(),
                          {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2],
                           uvs[0][2 * v], uvs[0][2 * v + 1], uvs[1][2 * v], uvs[1][2 * v + 1]});
    m.indices = indices(gltf, bin, get<int>(p, "indices", where));
    if (m.indices.size() % 3 != 0) fail(where + ": index count not a multiple of 3");
    for (std::uint32_t i : m.indices)
        if (i >= n) fail(where + ": index " + std::to_string(i) + " beyond its vertices");
    return m;
}

GLenum filter(const std::string& name, const std::string& where) {
    if (name == "nearest") return GL_NEAREST;
    if (name == "linear") return GL_LINEAR;
    fail(where + ": unknown filter '" + name + "'");
}

GLenum wrap(const std::string& name, const std::string& where) {
    if (name == "repeat") return GL_REPEAT;
    if (name == "mirrored-repeat") return GL_MIRRORED_REPEAT;
    if (name == "clamp-to-edge") return GL_CLAMP_TO_EDGE;
    fail(where + ": unknown wrap '" + name + "'");
}

// A texture of a material: the GL texture with every level of the frame's chain, its sampler
// object, the set it reads and KHR_texture_transform's columns as oitref computes them
// (shading/materials.cpp UvTransform: in double, rounded to float).
struct TextureBinding {
    GLuint texture = 0, sampler = 0;
    int texCoord = 0;
    float column0[2] = {1, 0}, column1[2] = {0, 1}, offset[2] = {0, 0};
};

// 8-bit RGBA codes as floats: UNORM (code / 255) or, for sRGB colour, the sRGB EOTF of the
// Vulkan specification's "sRGB EOTF" (the data format specification's), in double and rounded
// once, alpha linear: the texels a conforming sRGB texture decodes to before filtering.
std::vector<float> decode(const std::vector<unsigned char>& codes, bool srgb) {
    std::vector<float> out(codes.size());
    for (std::size_t i = 0; i < codes.size(); ++i) {
        const double c = codes[i] / 255.0;
        out[i] = !srgb || i % 4 == 3 ? float(c)
                 : c <= 0.04045      ? float(c / 12.92)
                                     : float(std::pow((c + 0.055) / 1.055, 2.4));
    }
    return out;
}

TextureBinding texture(const json& t, const fs::path& folder, const std::string& where,
                       bool floatTexels) {
    TextureBinding b;
    const auto levels = get<std::vector<std::string>>(t, "levels", where);
    const auto encoding = get<std::string>(t, "encoding", where);
    if (levels.empty() || levels.size() > 15)
        fail(where + ": 1 ... 15 levels (a chain of a texture up to 16384 texels a side)");
    if (encoding != "srgb" && encoding != "linear") fail(where + ": unknown encoding");
    int width0 = 0, height0 = 0;
    for (std::size_t level = 0; level < levels.size(); ++level) {
        const fs::path file = folder / levels[level];
        if (fs::path(levels[level]).has_parent_path()) fail(where + ": a level outside the frame");
        // The PNG's codes as they are: OpenImageIO would multiply its straight alpha in.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        auto in = OIIO::ImageInput::open(file.string(), &config);
        if (!in) fail(file.string() + ": " + OIIO::geterror());
        const OIIO::ImageSpec& spec = in->spec();
        if (spec.nchannels != 4 || spec.format != OIIO::TypeDesc::UINT8)
            fail(file.string() + ": 8-bit RGBA expected (what oitref export writes)");
        if (level == 0) {
            width0 = spec.width;
            height0 = spec.height;
            GLint largest = 0;
            glGetIntegerv(GL_MAX_TEXTURE_SIZE, &largest);
            if (width0 < 1 || height0 < 1 || width0 > largest || height0 > largest)
                fail(file.string() + ": more than GL_MAX_TEXTURE_SIZE (" + std::to_string(largest) +
                     ") texels a side");
            if ((std::max(width0, height0) >> (levels.size() - 1)) < 1)
                fail(where + ": more levels than a full chain of " + std::to_string(width0) + "x" +
                     std::to_string(height0) + " has");
            glCreateTextures(GL_TEXTURE_2D, 1, &b.texture);
            glTextureStorage2D(b.texture, GLsizei(levels.size()),
                               floatTexels          ? GL_RGBA32F
                               : encoding == "srgb" ? GL_SRGB8_ALPHA8
                                                    : GL_RGBA8,
                               width0, height0);
        }
        if (spec.width != std::max(1, width0 >> level) ||
            spec.height != std::max(1, height0 >> level))
            fail(file.string() + ": not the size of level " + std::to_string(level));
        std::vector<unsigned char> texels(std::size_t(spec.width) * std::size_t(spec.height) * 4);
        // Row 0 of the PNG is texel row 0, t = 0: what oitref samples at (0, 0) (its top left)
        // is what GL samples there.
        if (!in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, texels.data()))
            fail(file.string() + ": " + in->geterror());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        if (floatTexels) {
            const std::vector<float> decoded = decode(texels, encoding == "srgb");
            glTextureSubImage2D(b.texture, GLint(level), 0, 0, spec.width, spec.height, GL_RGBA,
                                GL_FLOAT, decoded.data());
        } else {
            glTextureSubImage2D(b.texture, GLint(level), 0, 0, spec.width, spec.height, GL_RGBA,
                                GL_UNSIGNED_BYTE, texels.data());
        }
        if (const GLenum e = glGetError(); e != GL_NO_ERROR)
            fail(file.string() + ": GL error 0x" + std::to_string(e) + " uploading it");
    }
    const json& s = t.at("sampler");
    const std::string sw = where + " sampler";
    const GLenum mag = filter(get<std::string>(s, "mag_filter", sw), sw);
    const GLenum min = filter(get<std::string>(s, "min_filter", sw), sw);
    const auto mipmapMode = get<std::string>(s, "mipmap_mode", sw);
    if (mipmapMode != "linear" && mipmapMode != "nearest")
        fail(sw + ": unknown mipmap_mode '" + mipmapMode + "'");
    const bool mipLinear = mipmapMode == "linear";
    const GLenum minMip = min == GL_NEAREST
                              ? (mipLinear ? GL_NEAREST_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST)
                              : (mipLinear ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR_MIPMAP_NEAREST);
    glCreateSamplers(1, &b.sampler);
    glSamplerParameteri(b.sampler, GL_TEXTURE_MAG_FILTER, GLint(mag));
    glSamplerParameteri(b.sampler, GL_TEXTURE_MIN_FILTER, GLint(minMip));
    glSamplerParameteri(b.sampler, GL_TEXTURE_WRAP_S,
                        GLint(wrap(get<std::string>(s, "wrap_u", sw), sw)));
    glSamplerParameteri(b.sampler, GL_TEXTURE_WRAP_T,
                        GLint(wrap(get<std::string>(s, "wrap_v", sw), sw)));
    glSamplerParameterf(b.sampler, GL_TEXTURE_LOD_BIAS, get<float>(s, "lod_bias", sw));
    glSamplerParameterf(b.sampler, GL_TEXTURE_MIN_LOD, get<float>(s, "min_lod", sw));
    glSamplerParameterf(b.sampler, GL_TEXTURE_MAX_LOD, get<float>(s, "max_lod", sw));
    b.texCoord = get<int>(t, "tex_coord", where);
    if (b.texCoord != 0 && b.texCoord != 1) fail(where + ": tex_coord must be 0 or 1");
    const json& tr = t.at("transform");
    const auto offset = get<std::array<float, 2>>(tr, "offset", where);
    const auto scale = get<std::array<float, 2>>(tr, "scale", where);
    const auto rotation = get<float>(tr, "rotation", where);
    const double cosine = std::cos(double(rotation)), sine = std::sin(double(rotation));
    b.column0[0] = float(cosine * scale[0]);
    b.column0[1] = float(-sine * scale[0]);
    b.column1[0] = float(sine * scale[1]);
    b.column1[1] = float(cosine * scale[1]);
    b.offset[0] = offset[0];
    b.offset[1] = offset[1];
    return b;
}

// What the fragment shader needs of a material (frame.json "materials").
struct MaterialBinding {
    float color[3], emissive[3], alpha, cutoff;
    int alphaMode;  // 0 blend, 1 mask, 2 opaque
    GLenum cull;    // GL_BACK, GL_FRONT, or 0 for none
    bool hasBase = false, hasEmissive = false;
    TextureBinding base, emissiveTexture;
};

MaterialBinding material(const json& m, const fs::path& folder, std::size_t index,
                         bool floatTexels) {
    const std::string where = "frame.json materials[" + std::to_string(index) + "]";
    MaterialBinding b{};
    if (get<std::string>(m, "model", where) != "unlit")
        fail(where + " (" + m.value("name", "") + "): model '" + m.value("model", "") +
             "': the peer draws unlit materials only");
    const json& alpha = m.at("alpha");
    if (get<std::string>(alpha, "kind", where + " alpha") != "constant")
        fail(where + ": alpha program '" + alpha.value("kind", "") +
             "': the peer draws constant alphas only");
    b.alpha = get<float>(alpha, "value", where);
    b.cutoff = get<float>(m, "alpha_cutoff", where);
    const auto mode = get<std::string>(m, "alpha_mode", where);
    b.alphaMode = mode == "blend" ? 0 : mode == "mask" ? 1 : mode == "opaque" ? 2 : -1;
    if (b.alphaMode < 0) fail(where + ": unknown alpha_mode '" + mode + "'");
    const auto cull = get<std::string>(m, "cull", where);
    if (cull != "back" && cull != "front" && cull != "none")
        fail(where + ": unknown cull '" + cull + "'");
    b.cull = cull == "back" ? GL_BACK : cull == "front" ? GL_FRONT : 0;
    const auto color = get<std::array<float, 3>>(m, "color", where);
    const auto emissive = get<std::array<float, 3>>(m, "emissive", where);
    for (int c = 0; c < 3; ++c) {
        b.color[c] = color[std::size_t(c)];
        b.emissive[c] = emissive[std::size_t(c)];
    }
    if (m.contains("metallic_roughness_texture"))
        fail(where + ": a metallic-roughness texture on an unlit material");
    if ((b.hasBase = m.contains("base_color_texture")))
        b.base =
            texture(m.at("base_color_texture"), folder, where + " base_color_texture", floatTexels);
    if ((b.hasEmissive = m.contains("emissive_texture")))
        b.emissiveTexture =
            texture(m.at("emissive_texture"), folder, where + " emissive_texture", floatTexels);
    return b;
}

const char* const kVertex = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 uv0;
layout(location = 2) in vec2 uv1;
layout(location = 0) uniform mat4 clipFromObject;
out vec2 vUv[2];
void main() {
    gl_Position = clipFromObject * vec4(position, 1.0);
    vUv[0] = uv0;
    vUv[1] = uv1;
})";

// oitref's unlit shading (shading/material.h evaluateSurface, evaluateLighting): colour x the
// base texel + emissive x the emissive texel, alpha x the base texel's alpha, then the alpha
// mode; the node holds the premultiplied colour in float, the window depth, and the draw and
// primitive index that order ties.
const char* const kBuild = R"(#version 450 core
in vec2 vUv[2];
layout(location = 1) uniform vec3 color;
layout(location = 2) uniform vec3 emissive;
layout(location = 3) uniform float alphaValue;
layout(location = 4) uniform float cutoff;
layout(location = 5) uniform int alphaMode;
layout(location = 6) uniform uint drawIndex;
layout(location = 7) uniform uint maxNodes;
layout(location = 8) uniform ivec2 hasTexture;   // base, emissive
layout(location = 9) uniform ivec2 texCoord;
layout(location = 10) uniform vec2 column0[2];
layout(location = 12) uniform vec2 column1[2];
layout(location = 14) uniform vec2 offset[2];
layout(location = 16) uniform int lodMode;  // FrameOptions::Lod
layout(binding = 0) uniform sampler2D baseTexture;
layout(binding = 1) uniform sampler2D emissiveTexture;
layout(binding = 0, r32ui) uniform coherent uimage2D heads;
layout(binding = 0) uniform atomic_uint nodeCount;
layout(std430, binding = 0) buffer Nodes { uint words[]; };

// KHR_texture_transform, with oitref's two products and two sums per coordinate: an fma would
// round once where oitref rounds twice.
vec2 transformed(int k) {
    vec2 uv = vUv[texCoord[k]];
    precise vec2 a = column0[k] * uv.x;
    precise vec2 b = column1[k] * uv.y;
    precise vec2 st = a + b;
    precise vec2 r = st + offset[k];
    return r;
}

// texture(), or textureLod at a level of detail computed here from the quad's coarse
// derivatives in level-0 texels (its top row and left column, as oitref takes them), to which
// the sampler still adds its bias and applies its clamps: the Vulkan specification's "Scale
// Factor Operation" (isotropic: log2 of the larger length), or llvmpipe's own (Mesa's gallivm
// lp_build_lod_selector: half of lp_build_fast_log2 of the larger squared length, where
// fast_log2(x) = e - 2 + 2m for x = m 2^e, m in [0.5, 1), the piecewise-linear log2 that is
// exact at powers of two and low by up to 0.086 between them).
vec4 sampled(sampler2D s, vec2 st) {
    if (lodMode == 0) return texture(s, st);
    vec2 size = vec2(textureSize(s, 0));
    vec2 dx = dFdxCoarse(st) * size, dy = dFdyCoarse(st) * size;
    if (lodMode == 1) return textureLod(s, st, log2(max(length(dx), length(dy))));
    float rho2 = max(dot(dx, dx), dot(dy, dy));
    if (!(rho2 > 0.0)) return textureLod(s, st, -1000.0);  // log2(0): the sampler's min_lod
    int e;
    float m = frexp(rho2, e);
    return textureLod(s, st, 0.5 * (float(e) - 2.0 + 2.0 * m));
}

void main() {
    vec3 c = color;
    vec3 e = emissive;
    float alpha = alphaValue;
    if (hasTexture.x != 0) {
        vec4 t = sampled(baseTexture, transformed(0));
        c *= t.rgb;
        alpha *= t.a;
    }
    if (hasTexture.y != 0) e *= sampled(emissiveTexture, transformed(1)).rgb;
    if (alphaMode == 1) alpha = alpha >= cutoff ? 1.0 : 0.0;
    else if (alphaMode == 2) alpha = 1.0;
    if (alphaMode != 2 && alpha < cutoff) discard;
    uint n = atomicCounterIncrement(nodeCount);
    if (n >= maxNodes) return;
    uint next = imageAtomicExchange(heads, ivec2(gl_FragCoord.xy), n);
    vec3 radiance = c + e;
    uint w = 8u * n;
    words[w] = floatBitsToUint(radiance.r * alpha);
    words[w + 1u] = floatBitsToUint(radiance.g * alpha);
    words[w + 2u] = floatBitsToUint(radiance.b * alpha);
    words[w + 3u] = floatBitsToUint(alpha);
    words[w + 4u] = floatBitsToUint(gl_FragCoord.z);
    words[w + 5u] = drawIndex;
    words[w + 6u] = uint(gl_PrimitiveID);
    words[w + 7u] = next;
})";

constexpr int kMaxLayers = 48;

// Insertion sort on (depth, draw, primitive) into a local array, then `over` front to back and
// the background last; a list longer than the array counts an overflow.
const std::string kResolve = "#version 450 core\n#define MAX_LAYERS " + std::to_string(kMaxLayers) +
                             R"(
layout(location = 0) uniform vec4 background;
layout(binding = 0, r32ui) uniform readonly uimage2D heads;
layout(binding = 1) uniform atomic_uint overflows;
layout(std430, binding = 0) buffer Nodes { uint words[]; };
out vec4 result;

bool before(float da, uint ka, uint pa, float db, uint kb, uint pb) {
    return da < db || (da == db && (ka < kb || (ka == kb && pa < pb)));
}

void main() {
    uint node[MAX_LAYERS];
    float depth[MAX_LAYERS];
    uint draw[MAX_LAYERS];
    uint prim[MAX_LAYERS];
    int count = 0;
    uint i = imageLoad(heads, ivec2(gl_FragCoord.xy)).r;
    while (i != 0xFFFFFFFFu) {
        if (count == MAX_LAYERS) { atomicCounterIncrement(overflows); break; }
        float d = uintBitsToFloat(words[8u * i + 4u]);
        uint k = words[8u * i + 5u], p = words[8u * i + 6u];
        int j = count++;
        while (j > 0 && before(d, k, p, depth[j - 1], draw[j - 1], prim[j - 1])) {
            node[j] = node[j - 1]; depth[j] = depth[j - 1]; draw[j] = draw[j - 1]; prim[j] = prim[j - 1];
            --j;
        }
        node[j] = i; depth[j] = d; draw[j] = k; prim[j] = p;
        i = words[8u * i + 7u];
    }
    vec4 acc = vec4(0.0);
    for (int j = 0; j < count && acc.a < 1.0; ++j) {
        uint w = 8u * node[j];
        vec4 c = vec4(uintBitsToFloat(words[w]), uintBitsToFloat(words[w + 1u]),
                      uintBitsToFloat(words[w + 2u]), uintBitsToFloat(words[w + 3u]));
        acc += (1.0 - acc.a) * c;
    }
    result = acc + (1.0 - acc.a) * background;
})";

struct Draw {
    GLuint vao = 0;
    GLsizei indexCount = 0;
    std::array<float, 16> clipFromObject{};
    std::size_t material = 0;
};

struct FrameObjects {
    std::vector<Draw> draws;
    std::vector<MaterialBinding> materials;
    std::array<float, 4> background{};
    int width = 0, height = 0;
};

Workload frameWorkload(const std::string& folderName, const FrameOptions& options) {
    const fs::path folder = folderName;
    const json frame = readJson(folder / "frame.json");
    const json gltf = readJson(folder / "scene.gltf");
    const std::vector<unsigned char> bin = readBytes(folder / "scene.bin");
    auto o = std::make_shared<FrameObjects>();
    const json& viewport = frame.at("viewport");
    o->width = get<int>(viewport, "width", "frame.json viewport");
    o->height = get<int>(viewport, "height", "frame.json viewport");
    if (o->width < 1 || o->height < 1 || o->width > 16384 || o->height > 16384)
        fail("frame.json viewport: not 1 ... 16384 pixels a side");
    o->background = get<std::array<float, 4>>(frame, "background", "frame.json");
    const json& materials = frame.at("materials");
    for (std::size_t m = 0; m < materials.size(); ++m)
        o->materials.push_back(material(materials[m], folder, m, options.floatTexels));
    const json& draws = frame.at("draws");
    for (std::size_t d = 0; d < draws.size(); ++d) {
        const std::string where = "frame.json draws[" + std::to_string(d) + "]";
        Draw draw;
        draw.clipFromObject = get<std::array<float, 16>>(draws[d], "clip_from_object", where);
        draw.material = get<std::size_t>(draws[d], "material", where);
        if (draw.material >= o->materials.size()) fail(where + ": material out of range");
        const MeshData m = mesh(gltf, bin, get<int>(draws[d], "mesh", where));
        draw.indexCount = GLsizei(m.indices.size());
        GLuint buffers[2];
        glCreateBuffers(2, buffers);
        glNamedBufferStorage(buffers[0], GLsizeiptr(m.vertices.size() * 4), m.vertices.data(), 0);
        glNamedBufferStorage(buffers[1], GLsizeiptr(m.indices.size() * 4), m.indices.data(), 0);
        glCreateVertexArrays(1, &draw.vao);
        glVertexArrayVertexBuffer(draw.vao, 0, buffers[0], 0, 7 * sizeof(float));
        glVertexArrayElementBuffer(draw.vao, buffers[1]);
        const GLint sizes[3] = {3, 2, 2};
        const GLuint offsets[3] = {0, 3 * sizeof(float), 5 * sizeof(float)};
        for (GLuint a = 0; a < 3; ++a) {
            glEnableVertexArrayAttrib(draw.vao, a);
            glVertexArrayAttribFormat(draw.vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
            glVertexArrayAttribBinding(draw.vao, a, 0);
        }
        o->draws.push_back(draw);
    }

    // 8 words a node in one storage block: llvmpipe's GL_MAX_SHADER_STORAGE_BLOCK_SIZE is
    // 128 MiB, 4 Mi nodes; a frame with more fragments is refused after its frame.
    const std::uint32_t maxNodes = 1u << 22;
    GLuint nodes = 0, counters = 0;
    glCreateBuffers(1, &nodes);
    glNamedBufferStorage(nodes, GLsizeiptr(maxNodes) * 32, nullptr, 0);
    glCreateBuffers(1, &counters);
    glNamedBufferStorage(counters, 8, nullptr, GL_DYNAMIC_STORAGE_BIT);
    const GLuint heads = makeTexture(GL_R32UI, o->width, o->height);
    const GLuint result = makeTexture(GL_RGBA32F, o->width, o->height);
    const GLuint resultFbo = makeFramebuffer(result, 0, 0);
    GLuint emptyFbo = 0, fullScreenVao = 0;
    glCreateFramebuffers(1, &emptyFbo);
    glNamedFramebufferParameteri(emptyFbo, GL_FRAMEBUFFER_DEFAULT_WIDTH, o->width);
    glNamedFramebufferParameteri(emptyFbo, GL_FRAMEBUFFER_DEFAULT_HEIGHT, o->height);
    glCreateVertexArrays(1, &fullScreenVao);
    const GLuint buildProgram = linkProgram(kVertex, kBuild);
    const GLuint resolveProgram = linkProgram(kFullScreenVertex, kResolve);

    Workload w;
    w.resultFramebuffer = resultFbo;
    w.note = std::string("per-pixel linked lists of float nodes, sorted on (depth, draw, "
                         "primitive); ") +
             (options.lod == FrameOptions::Lod::Implicit ? "texture()"
              : options.lod == FrameOptions::Lod::Vulkan ? "textureLod at the Vulkan LOD"
                                                         : "textureLod at llvmpipe's LOD") +
             (options.floatTexels ? ", texels decoded to float on the CPU" : ", 8-bit texels");
    w.frame = [=] {
        glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
        glViewport(0, 0, o->width, o->height);
        const GLuint none = 0xFFFFFFFFu, zero[2] = {0, 0};
        glClearTexImage(heads, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &none);
        glNamedBufferSubData(counters, 0, 8, zero);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, nodes);
        glBindBufferRange(GL_ATOMIC_COUNTER_BUFFER, 0, counters, 0, 4);
        glBindBufferRange(GL_ATOMIC_COUNTER_BUFFER, 1, counters, 4, 4);
        glBindImageTexture(0, heads, 0, GL_FALSE, 0, GL_READ_WRITE, GL_R32UI);
        glBindFramebuffer(GL_FRAMEBUFFER, emptyFbo);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glFrontFace(GL_CCW);
        glUseProgram(buildProgram);
        glUniform1ui(7, maxNodes);
        glUniform1i(16, int(options.lod));
        for (std::size_t d = 0; d < o->draws.size(); ++d) {
            const Draw& draw = o->draws[d];
            const MaterialBinding& m = o->materials[draw.material];
            if (m.cull) {
                glEnable(GL_CULL_FACE);
                glCullFace(m.cull);
            } else {
                glDisable(GL_CULL_FACE);
            }
            glUniformMatrix4fv(0, 1, GL_FALSE, draw.clipFromObject.data());
            glUniform3fv(1, 1, m.color);
            glUniform3fv(2, 1, m.emissive);
            glUniform1f(3, m.alpha);
            glUniform1f(4, m.cutoff);
            glUniform1i(5, m.alphaMode);
            glUniform1ui(6, GLuint(d));
            glUniform2i(8, m.hasBase, m.hasEmissive);
            glUniform2i(9, m.base.texCoord, m.emissiveTexture.texCoord);
            const TextureBinding* t[2] = {&m.base, &m.emissiveTexture};
            for (int k = 0; k < 2; ++k) {
                glUniform2fv(10 + k, 1, t[k]->column0);
                glUniform2fv(12 + k, 1, t[k]->column1);
                glUniform2fv(14 + k, 1, t[k]->offset);
                glBindTextureUnit(GLuint(k), t[k]->texture);
                glBindSampler(GLuint(k), t[k]->sampler);
            }
            glBindVertexArray(draw.vao);
            glDrawElements(GL_TRIANGLES, draw.indexCount, GL_UNSIGNED_INT, nullptr);
        }
        glDisable(GL_CULL_FACE);
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT |
                        GL_ATOMIC_COUNTER_BARRIER_BIT);
        glBindFramebuffer(GL_FRAMEBUFFER, resultFbo);
        glUseProgram(resolveProgram);
        glUniform4fv(0, 1, o->background.data());
        glBindVertexArray(fullScreenVao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
        glMemoryBarrier(GL_ATOMIC_COUNTER_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
        GLuint counts[2] = {0, 0};
        glGetNamedBufferSubData(counters, 0, 8, counts);
        if (counts[0] > maxNodes)
            fail(std::to_string(counts[0]) + " fragments, more than the " +
                 std::to_string(maxNodes) + " nodes of the lists");
        if (counts[1] > 0)
            fail(std::to_string(counts[1]) + " pixels with more than " +
                 std::to_string(kMaxLayers) + " fragments");
    };
    w.width = o->width;
    w.height = o->height;
    return w;
}

}  // namespace

Workload makeFrameWorkload(const std::string& folder, const FrameOptions& options) {
    try {
        return frameWorkload(folder, options);
    } catch (const json::exception& e) {
        // A member missing, or of another type, where get() did not name it.
        fail(folder + ": the frame does not hold what oitref export writes: " + e.what());
    }
}

}  // namespace oitref::peer
