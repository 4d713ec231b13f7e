// Materials as fragment callbacks. A Material is a variant of plain parameter structs; the
// rasterizer resolves the alternative once per triangle (std::visit) and then runs a fragment
// loop specialised for it, so no fragment pays for a virtual call. shade() is the callback: the
// same pure function is called by the rasterizer and by the ground-truth ray tracer.
#pragma once

#include "alpha_program.h"
#include "fragment.h"
#include "lights.h"
#include "texture.h"

#include <glm/glm.hpp>

#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

namespace oitref {

enum class CullMode { Back, Front, None };

// What a material does with its alpha (glTF 2.0's alphaMode). Blend: the alpha is the opacity,
// fragments below alphaCutoff are discarded. Mask: alpha testing, per fragment: discarded below
// alphaCutoff, fully opaque at or above it. Opaque: every fragment is opaque, whatever the
// alpha program and the texture say.
enum class AlphaMode { Blend, Mask, Opaque };

// Its name in scene files and frame.json: "blend", "mask", "opaque".
inline std::string_view alphaModeName(AlphaMode m) {
    return m == AlphaMode::Blend ? "blend" : m == AlphaMode::Mask ? "mask" : "opaque";
}

// KHR_texture_transform's affine map of the texture coordinates: translation(offset) *
// rotation * scale, the rotation "counter-clockwise around the origin" in glTF's UV space,
// whose v axis points down: u' = cos sx u + sin sy v + offset.x, v' = -sin sx u + cos sy v +
// offset.y. That is the matrix of KhronosGroup/glTF issue #1563, which the implementations
// (Babylon.js, three.js, Blender) and the TextureTransformTest sample agree on; the GLSL
// listing of the extension's README has the other sign, a counter-clockwise rotation in a
// v-up space, and renders that sample's rotation arrow onto its "Error" marker. The columns
// are computed once, in double and rounded to float; a fragment then takes two products and
// two sums per coordinate, in that order. The identity leaves the coordinates' bits alone.
// Immutable, so that the columns always follow the parameters (the oracle reads those).
class UvTransform {
public:
    UvTransform() = default;
    UvTransform(glm::vec2 offset, float rotation, glm::vec2 scale);
    glm::vec2 offset() const { return offset_; }
    float rotation() const { return rotation_; }  // radians
    glm::vec2 scale() const { return scale_; }
    bool isIdentity() const { return identity_; }
    glm::vec2 apply(glm::vec2 uv) const {
        return identity_ ? uv
                         : glm::vec2(column0_.x * uv.x + column1_.x * uv.y + offset_.x,
                                     column0_.y * uv.x + column1_.y * uv.y + offset_.y);
    }

private:
    glm::vec2 offset_{0.0f};
    float rotation_ = 0.0f;
    glm::vec2 scale_{1.0f};
    glm::vec2 column0_{1.0f, 0.0f}, column1_{0.0f, 1.0f};
    bool identity_ = true;
};

// Where a fragment samples a texture: its transformed coordinates and their implicit
// derivatives across the quad (kTextureDerivatives).
struct TextureCoordinates {
    glm::vec2 st, dSTdx, dSTdy;
};

// A texture a material reads (glTF's textureInfo with its sampler): the image, shared by the
// materials that name it, the sampler, the texture coordinate set it reads (0: the mesh's uvs,
// 1: its uvs1; glTF's texCoord), the coordinates' transform, and where it came from (a file, or
// the generator of a built-in scene), for messages. Empty when the material has none.
struct TextureSlot {
    std::shared_ptr<const Texture> texture;
    Sampler sampler;
    int texCoord = 0;  // 0 or 1 (kUvSets)
    UvTransform transform;
    std::string source;

    explicit operator bool() const { return texture != nullptr; }
    // The fragment's transformed texture coordinates, with the implicit derivatives of the
    // transformed coordinates across the quad (a fragment shader that transforms its input
    // first, as the extension's GLSL does, then calls texture()).
    TextureCoordinates coordinates(const FragmentInput& in) const {
        const int self = quadLane(in.pixel);
        const glm::vec2 uv = texCoord == 0 ? in.uv : in.uv1;
        const QuadValues<glm::vec2>& quad = texCoord == 0 ? in.uvQuad : in.uv1Quad;
        if (transform.isIdentity())
            return {uv, quad.dFdx(self, kTextureDerivatives), quad.dFdy(self, kTextureDerivatives)};
        QuadValues<glm::vec2> st;
        for (std::size_t k = 0; k < 4; ++k) st.lane[k] = transform.apply(quad.lane[k]);
        return {transform.apply(uv), st.dFdx(self, kTextureDerivatives),
                st.dFdy(self, kTextureDerivatives)};
    }
    // The filtered texel there (OpImageSampleImplicitLod).
    glm::vec4 sample(const FragmentInput& in) const {
        const TextureCoordinates c = coordinates(in);
        return oitref::sample(*texture, sampler, c.st, c.dSTdx, c.dSTdy);
    }
};

// Fields every material has. A model whose surface can be the same at every fragment of a
// triangle declares `static constexpr bool kMayBeUniform = true` (see readsAttributes): its
// surface then depends on no fragment input, and its light evaluation reads neither the
// position nor the lights. Only such a model may answer readsAttributes false, which is checked
// at compile time, and the A-buffer's resolve evaluates such a surface again from the material
// instead of reading a stored one.
struct MaterialBase {
    static constexpr bool kMayBeUniform = false;
    std::string name;
    AlphaProgram alpha;
    CullMode cull = CullMode::Back;  // None = two-sided
    AlphaMode alphaMode = AlphaMode::Blend;
    float alphaCutoff = 0.0f;  // fragments with alpha below this are discarded
    // Multiplies the colour and the alpha (glTF's baseColorTexture times baseColorFactor).
    TextureSlot baseColorTexture;
    // Multiplies the emissive colour (glTF's emissiveTexture times emissiveFactor).
    TextureSlot emissiveTexture;
};

// Colour + alpha, no lighting: for tests and analytic scenes.
struct UnlitMaterial : MaterialBase {
    static constexpr bool kMayBeUniform = true;  // with a constant alpha
    glm::vec3 color{1.0f};
    glm::vec3 emissive{0.0f};
};

// Diffuse BRDF base/pi under the scene's lights and ambient term.
struct LambertMaterial : MaterialBase {
    glm::vec3 color{1.0f};
    glm::vec3 emissive{0.0f};
};

// Energy-normalised Blinn-Phong: diffuse base/pi plus specular * (n+8)/(8 pi) * cos(n,h)^n.
struct BlinnPhongMaterial : MaterialBase {
    glm::vec3 color{1.0f};
    glm::vec3 emissive{0.0f};
    glm::vec3 specular{0.04f};
    float shininess = 32.0f;
};

// Physically based, as seed 000 shades (Karis 2013, "Real Shading in Unreal Engine 4"): a
// Lambert diffuse lobe of baseColor (1 - metallic) / pi and a GGX / Trowbridge-Reitz specular
// lobe D F G / (4 n.l n.v) with Schlick's Fresnel from F0 = mix(0.04, baseColor, metallic)
// and the Smith-Schlick-GGX geometry term with k = (roughness + 1)^2 / 8.
struct PbrMaterial : MaterialBase {
    glm::vec3 color{1.0f};  // base colour
    glm::vec3 emissive{0.0f};
    float roughness = 0.5f;  // perceptual: the GGX alpha is roughness^2
    float metallic = 0.0f;
    // glTF's metallicRoughnessTexture: roughness times its green channel, metallic times its
    // blue, values in [0, 1] (the readers refuse a float texture beyond).
    TextureSlot metallicRoughnessTexture;
};

// Whether `t` can be a metallic-roughness texture: no colour channel above 1 (an 8-bit texture
// never has one; a float one may, and would take metallic past 1).
inline bool fitsMetallicRoughness(const Texture& t) {
    return t.largestColor() <= 1.0f;
}

using Material = std::variant<UnlitMaterial, LambertMaterial, BlinnPhongMaterial, PbrMaterial>;

// std::visit for per-fragment paths: a switch that inlines. GCC kept std::visit over the four
// alternatives out of line in the A-buffer's resolve (planes-16 stage 2, 1 thread: 53 ms with
// it, 41 ms with this).
template <class F>
[[gnu::always_inline]] inline decltype(auto) visitMaterial(const Material& m, F&& f) {
    static_assert(std::variant_size_v<Material> == 4);
    switch (m.index()) {
    case 0: return f(*std::get_if<0>(&m));
    case 1: return f(*std::get_if<1>(&m));
    case 2: return f(*std::get_if<2>(&m));
    default: return f(*std::get_if<3>(&m));
    }
}

inline const MaterialBase& base(const Material& m) {
    return std::visit([](const auto& v) -> const MaterialBase& { return v; }, m);
}

// The textures a material can read, as glTF 2.0's material names them ("Materials"; their
// encodings: scenes/texture_file.h roleEncoding).
enum class TextureRole { BaseColor, Emissive, MetallicRoughness };

// Its key in scene files and frame.json: "base_color_texture", "emissive_texture",
// "metallic_roughness_texture".
inline std::string_view textureKey(TextureRole r) {
    return r == TextureRole::BaseColor  ? "base_color_texture"
           : r == TextureRole::Emissive ? "emissive_texture"
                                        : "metallic_roughness_texture";
}

// Calls f(role, slot) for each texture `m` has, in TextureRole order.
template <class M, class F> void forEachTexture(const M& m, F&& f) {
    static_assert(std::is_base_of_v<MaterialBase, M>);
    if (m.baseColorTexture) f(TextureRole::BaseColor, m.baseColorTexture);
    if (m.emissiveTexture) f(TextureRole::Emissive, m.emissiveTexture);
    if constexpr (std::is_same_v<M, PbrMaterial>)
        if (m.metallicRoughnessTexture)
            f(TextureRole::MetallicRoughness, m.metallicRoughnessTexture);
}
template <class F> void forEachTexture(const Material& m, F&& f) {
    std::visit([&](const auto& v) { forEachTexture(v, f); }, m);
}

// Whether the material reads a texture.
template <class M> bool textured(const M& m) {
    bool any = false;
    forEachTexture(m, [&](TextureRole, const TextureSlot&) { any = true; });
    return any;
}

// Whether shading reads any fragment input (interpolated world position, normal, uv, view
// depth, or the pixel). When it does not, the surface is the same at every fragment of a
// triangle: the rasterizer evaluates it once per triangle and skips perspective-correct
// interpolation, and the A-buffer stores the triangle rather than the surface. Its light
// evaluation must then read no fragment input and no light either: a model says so with
// kMayBeUniform, and only such a model can answer false (Unlit with a constant alpha).
template <class M> bool readsAttributes(const M& m) {
    static_assert(std::is_base_of_v<MaterialBase, M>);
    if constexpr (M::kMayBeUniform)
        return !m.alpha.isConstant() || textured(m);
    else
        return true;
}

// The texture coordinate sets a mesh can have (glTF's TEXCOORD_0 and TEXCOORD_1).
inline constexpr int kUvSets = 2;

// Whether a texture of `m` reads set `set`: the fragment's uv1 (set 1) and the quad of the set
// (FragmentInput::uvQuad, uv1Quad) must then be filled.
template <class M> bool readsUvSet(const M& m, int set) {
    bool reads = false;
    forEachTexture(m, [&](TextureRole, const TextureSlot& t) { reads |= t.texCoord == set; });
    return reads;
}

// What a material's fragments can be, known before shading: strategies skip whole triangles in
// passes that would reject all their fragments (an opaque pass over a glass pane).
enum class Opacity { AlwaysOpaque, NeverOpaque, Varies };

inline Opacity opacityOf(const MaterialBase& m) {
    if (m.alphaMode == AlphaMode::Opaque) return Opacity::AlwaysOpaque;
    if (!m.alpha.isConstant() || m.baseColorTexture) return Opacity::Varies;
    const bool opaque =
        m.alphaMode == AlphaMode::Mask ? m.alpha.value >= m.alphaCutoff : m.alpha.value >= 1.0f;
    return opaque ? Opacity::AlwaysOpaque : Opacity::NeverOpaque;
}

// The opacity of a fragment whose alpha program and texture give `alpha`, under the material's
// alpha mode.
inline float applyAlphaMode(const MaterialBase& m, float alpha) {
    switch (m.alphaMode) {
    case AlphaMode::Blend: return alpha;
    case AlphaMode::Mask: return alpha >= m.alphaCutoff ? 1.0f : 0.0f;
    case AlphaMode::Opaque: return 1.0f;
    }
    return alpha;
}

inline constexpr float kInvPi = 0.31830988618379067f;

// Shading runs in two steps, as in a deferred pipeline (seed 000 §3): the material callback
// turns a fragment into a Surface, and the light evaluation turns the Surface into outgoing
// radiance. A strategy that defers lighting (G-/A-buffer) stores the Surface between them.

// The unit shading normal of a fragment, turned towards the viewer on back faces.
inline glm::vec3 shadingNormal(const FragmentInput& in) {
    const float len2 = glm::dot(in.normal, in.normal);
    const glm::vec3 n = len2 > 0.0f ? in.normal / glm::sqrt(len2) : glm::vec3(0.0f, 0.0f, 1.0f);
    return in.frontFacing ? n : -n;
}

// The texels of a fragment's textures sampled before its callback, by role (the rasterizer
// samples a row of fragments a vector at a time, raster/texture_rows.h): what
// TextureSlot::sample gives, bit for bit.
struct SampledTexels {
    glm::vec4 role[3];
    glm::vec4 of(TextureRole r) const { return role[std::size_t(r)]; }
};

// Step 1, the material callback: the surface at a fragment (roughness and metallic from the
// physically based model, defaults for the others). Built in one expression and returned by
// value, so that it can stay in registers on its way into a sink: a Surface assembled field by
// field in memory (or inside a std::optional) and then copied whole makes the copy's wide loads
// wait for the narrow stores (a failed store-to-load forward), 4-6x the cost of the record
// writes in a micro-benchmark of the A-buffer's insertion.
// `sampled` gives the texels of its textures where they were sampled before; without it the
// callback samples them.
template <class M>
[[gnu::always_inline]] inline Surface evaluateSurface(const M& m, const FragmentInput& in,
                                                      const SampledTexels* sampled = nullptr) {
    const auto sample = [&](TextureRole r, const TextureSlot& slot) {
        return sampled ? sampled->of(r) : slot.sample(in);
    };
    float roughness = 0.5f, metallic = 0.0f;
    if constexpr (std::is_same_v<M, PbrMaterial>) {
        roughness = m.roughness;
        metallic = m.metallic;
    }
    glm::vec3 color = m.color, emissive = m.emissive;
    float alpha = m.alpha.evaluate(in);
    if (m.baseColorTexture) {
        const glm::vec4 texel = sample(TextureRole::BaseColor, m.baseColorTexture);
        color *= glm::vec3(texel);
        alpha *= texel.a;
    }
    if (m.emissiveTexture) emissive *= glm::vec3(sample(TextureRole::Emissive, m.emissiveTexture));
    if constexpr (std::is_same_v<M, PbrMaterial>) {
        if (m.metallicRoughnessTexture) {
            const glm::vec4 texel =
                sample(TextureRole::MetallicRoughness, m.metallicRoughnessTexture);
            roughness *= texel.g;
            metallic *= texel.b;
        }
    }
    return {color,     applyAlphaMode(m, alpha),
            emissive,  readsAttributes(m) ? shadingNormal(in) : glm::vec3(0.0f, 0.0f, 1.0f),
            roughness, metallic};
}

// Whether the material discards the fragment whose surface is `s` (alpha below its cutoff; in
// Mask mode alpha is 0 or 1 by then, 0 where it was below).
inline bool discards(const MaterialBase& m, const Surface& s) {
    return m.alphaMode != AlphaMode::Opaque && s.alpha < m.alphaCutoff;
}

// Step 2, light evaluation: the radiance leaving `s` at `position` towards `eye`, under
// `lights`: a LightSet (all of them) or a LightCell of a light grid (those that may reach the
// cell), anything with LightSet's forEachLight. Unlit is inline because the analytic scenes
// and benchmarks run it on every pixel; the others are defined, for both light sources, in
// materials.cpp.
template <class Lights>
inline glm::vec3 evaluateLighting(const UnlitMaterial&, const Surface& s, const glm::vec3&,
                                  const Lights&, const glm::vec3&) {
    return s.baseColor + s.emissive;
}
template <class Lights>
glm::vec3 evaluateLighting(const LambertMaterial& m, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3& eye);
template <class Lights>
glm::vec3 evaluateLighting(const BlinnPhongMaterial& m, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3& eye);
template <class Lights>
glm::vec3 evaluateLighting(const PbrMaterial& m, const Surface& s, const glm::vec3& position,
                           const Lights& lights, const glm::vec3& eye);

// An upper bound, in double, of every channel of the radiance evaluateLighting can return for a
// fragment of `m` under `lights`, wherever the fragment lies and whichever way it faces (the
// derivation is beside it, in materials.cpp). A scene whose bound is beyond float's range could
// shade an infinity; scenes/scene.h refuses it.
double radianceBound(const Material& m, const LightSet& lights);

// Both steps: what the rasterizer and the reference call for every fragment.
template <class M>
ShadedFragment shade(const M& m, const FragmentInput& in, const LightSet& lights,
                     const glm::vec3& eye) {
    const Surface s = evaluateSurface(m, in);
    if (discards(m, s)) return {glm::vec3(0.0f), 0.0f, true};
    return {evaluateLighting(m, s, in.worldPosition, lights, eye), s.alpha, false};
}

inline ShadedFragment shade(const Material& m, const FragmentInput& in, const LightSet& lights,
                            const glm::vec3& eye) {
    return std::visit([&](const auto& v) { return shade(v, in, lights, eye); }, m);
}

}  // namespace oitref
