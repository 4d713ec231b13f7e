// The lit rows (lit_rows.h), once per Highway target: this file includes itself through
// hwy/foreach_target.h, which compiles the HWY_NAMESPACE part for each target, and each target
// compiles shading/lighting-inl.h's formulas over its vectors.
#include "raster/lit_rows.h"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

// Every target, the scalar emulation included, as oit/framebuffer_rows.cpp: the tests compare
// their bits.
#ifndef HWY_COMPILE_ALL_ATTAINABLE
#define HWY_COMPILE_ALL_ATTAINABLE
#endif
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/lit_rows.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace oitref::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using VF = hn::Vec<DF>;
using MF = hn::Mask<DF>;

static_assert(HWY_MAX_BYTES / sizeof(float) <= std::size_t(limits::kSimdPad),
              "a vector of this target is longer than the rows' padding (limits::kSimdPad)");

// The arithmetic of shading/lighting-inl.h over this target's vectors. Each operation rounds as
// the scalar one does: IEEE add, subtract, multiply, divide and square root; pow is std::pow
// lane by lane, as glm::pow calls it.
struct VectorMath {
    using V = VF;
    static VF k(float c) { return hn::Set(DF(), c); }
    static MF less(VF a, VF b) { return a < b; }
    static VF select(MF m, VF a, VF b) { return hn::IfThenElse(m, a, b); }
    static VF neg(VF x) { return hn::Neg(x); }
    static VF sqrt(VF x) { return hn::Sqrt(x); }
    static VF pow(VF x, float e) {
        const DF df;
        HWY_ALIGN float each[HWY_MAX_BYTES / sizeof(float)];
        hn::Store(x, df, each);
        for (std::size_t i = 0; i < hn::Lanes(df); ++i) each[i] = std::pow(each[i], e);
        return hn::Load(df, each);
    }
};

namespace lanes {
#include "shading/lighting-inl.h"
}  // namespace lanes

using V3F = lanes::V3<VectorMath>;

inline V3F load3(const float* x, const float* y, const float* z, int j) {
    const DF df;
    return {hn::LoadU(df, x + j), hn::LoadU(df, y + j), hn::LoadU(df, z + j)};
}

// Runs model(surface, position) over the row's fragments, a vector at a time.
template <class Model> void lightLanes(LitRow& row, RadianceRow& out, const Model& model) {
    const DF df;
    const int width = int(hn::Lanes(df));
    // The lanes past the last fragment compute on zeros rather than on uninitialized memory.
    for (float* a :
         {row.px, row.py, row.pz, row.nx, row.ny, row.nz, row.baseR, row.baseG, row.baseB,
          row.emissiveR, row.emissiveG, row.emissiveB, row.roughness, row.metallic})
        std::fill(a + row.n, a + row.n + width, 0.0f);
    for (int j = 0; j < row.n; j += width) {
        const lanes::SurfaceOf<VectorMath> s{
            load3(row.baseR, row.baseG, row.baseB, j),
            load3(row.emissiveR, row.emissiveG, row.emissiveB, j), load3(row.nx, row.ny, row.nz, j),
            hn::LoadU(df, row.roughness + j), hn::LoadU(df, row.metallic + j)};
        const V3F c = model(s, load3(row.px, row.py, row.pz, j));
        hn::StoreU(c.x, df, out.r + j);
        hn::StoreU(c.y, df, out.g + j);
        hn::StoreU(c.z, df, out.b + j);
    }
}

template <class Lights>
void lambertRow(LitRow& row, const Lights& lights, const glm::vec3& ambient, RadianceRow& out) {
    lightLanes(row, out, [&](const lanes::SurfaceOf<VectorMath>& s, const V3F& p) {
        return lanes::lambert<VectorMath>(s, p, lights, ambient);
    });
}
template <class Lights>
void blinnPhongRow(const BlinnPhongMaterial& m, LitRow& row, const Lights& lights,
                   const glm::vec3& ambient, const glm::vec3& eye, RadianceRow& out) {
    lightLanes(row, out, [&](const lanes::SurfaceOf<VectorMath>& s, const V3F& p) {
        return lanes::blinnPhong<VectorMath>(m, s, p, lights, ambient, eye);
    });
}
template <class Lights>
void pbrRow(LitRow& row, const Lights& lights, const glm::vec3& ambient, const glm::vec3& eye,
            RadianceRow& out) {
    lightLanes(row, out, [&](const lanes::SurfaceOf<VectorMath>& s, const V3F& p) {
        return lanes::pbr<VectorMath>(s, p, lights, ambient, eye);
    });
}

// The exported entry points, one per model and kind of lights (HWY_EXPORT takes functions, not
// templates).
void LambertSetRow(const LambertMaterial&, LitRow& row, const LightSet& lights, const glm::vec3&,
                   RadianceRow& out) {
    lambertRow(row, lights, lights.ambient, out);
}
void LambertCellRow(const LambertMaterial&, LitRow& row, const LightCell& cell, const glm::vec3&,
                    RadianceRow& out) {
    lambertRow(row, cell, cell.lights->ambient, out);
}
void BlinnPhongSetRow(const BlinnPhongMaterial& m, LitRow& row, const LightSet& lights,
                      const glm::vec3& eye, RadianceRow& out) {
    blinnPhongRow(m, row, lights, lights.ambient, eye, out);
}
void BlinnPhongCellRow(const BlinnPhongMaterial& m, LitRow& row, const LightCell& cell,
                       const glm::vec3& eye, RadianceRow& out) {
    blinnPhongRow(m, row, cell, cell.lights->ambient, eye, out);
}
void PbrSetRow(const PbrMaterial&, LitRow& row, const LightSet& lights, const glm::vec3& eye,
               RadianceRow& out) {
    pbrRow(row, lights, lights.ambient, eye, out);
}
void PbrCellRow(const PbrMaterial&, LitRow& row, const LightCell& cell, const glm::vec3& eye,
                RadianceRow& out) {
    pbrRow(row, cell, cell.lights->ambient, eye, out);
}

}  // namespace oitref::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace oitref {

HWY_EXPORT(LambertSetRow);
HWY_EXPORT(LambertCellRow);
HWY_EXPORT(BlinnPhongSetRow);
HWY_EXPORT(BlinnPhongCellRow);
HWY_EXPORT(PbrSetRow);
HWY_EXPORT(PbrCellRow);

void lightRow(const LambertMaterial& m, LitRow& row, const LightSet& lights, const glm::vec3& eye,
              RadianceRow& out) {
    HWY_DYNAMIC_DISPATCH(LambertSetRow)(m, row, lights, eye, out);
}
void lightRow(const LambertMaterial& m, LitRow& row, const LightCell& cell, const glm::vec3& eye,
              RadianceRow& out) {
    HWY_DYNAMIC_DISPATCH(LambertCellRow)(m, row, cell, eye, out);
}
void lightRow(const BlinnPhongMaterial& m, LitRow& row, const LightSet& lights,
              const glm::vec3& eye, RadianceRow& out) {
    HWY_DYNAMIC_DISPATCH(BlinnPhongSetRow)(m, row, lights, eye, out);
}
void lightRow(const BlinnPhongMaterial& m, LitRow& row, const LightCell& cell, const glm::vec3& eye,
              RadianceRow& out) {
    HWY_DYNAMIC_DISPATCH(BlinnPhongCellRow)(m, row, cell, eye, out);
}
void lightRow(const PbrMaterial& m, LitRow& row, const LightSet& lights, const glm::vec3& eye,
              RadianceRow& out) {
    HWY_DYNAMIC_DISPATCH(PbrSetRow)(m, row, lights, eye, out);
}
void lightRow(const PbrMaterial& m, LitRow& row, const LightCell& cell, const glm::vec3& eye,
              RadianceRow& out) {
    HWY_DYNAMIC_DISPATCH(PbrCellRow)(m, row, cell, eye, out);
}

}  // namespace oitref
#endif  // HWY_ONCE
