// How moment-based OIT keeps a pixel's moments, and what that costs in precision: float32,
// half (IEEE binary16) or unorm16 storage of the moments beyond b_0, which stays in float32
// in every configuration, as in the paper's code (Münstermann et al. 2018 and its supplementary
// code, released as CC0, whose constants these are).
//
// - float32: each fragment adds its moments to 32-bit sums (additive blending into RG32F /
//   RGBA32F targets): no pixel synchronization needed; the moments are normalized by b_0 at
//   resolve.
// - half: the same sums, rounded to binary16 after every addition (additive blending into
//   RGBA16F targets, the engines' cheap choice). The paper has no bias for it: it gets the
//   paper's 16-bit bias strengths, blending towards the 32-bit vectors (the 16-bit vectors
//   belong to the quantized path, and half stores the plain moments as float32 does).
// - unorm16: the paper's 16-bit path, which needs pixel synchronization (rasterizer ordered
//   views): each fragment reads the pixel's normalized moments, adds its own and writes them
//   back normalized by the new b_0, rounded to 16-bit UNORM. Power moments go through the
//   paper's quantization transforms (one matrix for the odd and one for the even moments,
//   and an offset), which spread the moments of any distribution on [-1, 1] over [0, 1];
//   trigonometric ones are stored as b / 2 + 1 / 2.
//
// The moment bias (the values the paper's code sets per configuration) grows as precision
// falls: it is what keeps the reconstruction's matrices positive definite.
#pragma once

#include "moment_math.h"

#include <cstdint>
#include <type_traits>

namespace oitref::moments {

enum class Storage { Float32, Half, Unorm16 };

// The paper's 16-bit transform of n's 2n power moments (basisAt's layout: b_1 ... b_2n):
// q = Q b + offset, and its inverse. Linear in b but for the offset.
void quantizePower(int n, const float* b, float* q);
void dequantizePower(int n, const float* q, float* b);

// The paper's moment bias for the basis, n and storage, and, for power moments, the vector the
// bias blends the moments towards (2n values).
float momentBias(Basis basis, int n, Storage storage);
const float* powerBiasVector(int n, Storage storage);

// One stored moment value: a float, or the 16 bits of a half or unorm16.
template <Storage S> using Stored = std::conditional_t<S == Storage::Float32, float, std::uint16_t>;

// Adds a fragment of absorbance `a` with basis values `basis` (2n, basisAt) to a pixel's
// zeroth moment b0 and stored moments m (2n), as storage S does.
template <Storage S>
void accumulate(Basis basis, int n, float& b0, Stored<S>* m, float a, const float* values);

// The pixel's moments normalized by its b0 > 0 (2n values), as the resolve reads them.
template <Storage S> void normalize(Basis basis, int n, float b0, const Stored<S>* m, float* out);

}  // namespace oitref::moments
