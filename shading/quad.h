// The 2x2 pixel quad of a fragment and the derivatives a fragment shader takes across it (GLSL
// 4.60 §8.14.1 "Derivative Functions"): the value of an interpolated input at the centres of
// the quad's four pixels, covered or not (a GPU runs helper invocations for the uncovered ones,
// whose inputs are the triangle's planes extrapolated), and dFdx/dFdy as differences of them.
// The rasterizer and the reference fill a QuadValues from the same triangle's exact edge values
// at the same pixel centres (raster/triangle_setup.h quadUv), so that both take the same
// derivatives, bit for bit (docs/pipeline.md "Quads and derivatives").
#pragma once

#include <glm/glm.hpp>

#include <array>

namespace oitref {

// Lanes in the order of the quad's pixels: top left, top right, bottom left, bottom right. The
// quad of pixel (x, y) is the one at (x & ~1, y & ~1); rows grow downwards (row 0 is the top
// row, Vulkan's framebuffer coordinates), so dFdy is the value one row down minus this row's.
enum QuadLane { kTopLeft = 0, kTopRight = 1, kBottomLeft = 2, kBottomRight = 3 };

inline int quadLane(glm::ivec2 pixel) {
    return (pixel.x & 1) | (pixel.y & 1) << 1;
}

// GLSL's two derivative precisions. Fine: the difference inside the fragment's own row (dFdx)
// or column (dFdy). Coarse: one value per quad, which GLSL leaves to the implementation; here
// the top row and the left column (TR - TL, BL - TL), as Direct3D defines its coarse
// derivatives and as Mesa's llvmpipe takes a texture's implicit derivatives.
enum class DerivativePrecision { Coarse, Fine };

template <class T> struct QuadValues {
    std::array<T, 4> lane{};

    T dFdx(int self, DerivativePrecision p) const {
        const int row = p == DerivativePrecision::Fine ? self & 2 : 0;
        return lane[std::size_t(row | 1)] - lane[std::size_t(row)];
    }
    T dFdy(int self, DerivativePrecision p) const {
        const int column = p == DerivativePrecision::Fine ? self & 1 : 0;
        return lane[std::size_t(column | 2)] - lane[std::size_t(column)];
    }
};

// The precision of the implicit derivatives texture() takes (OpImageSampleImplicitLod): coarse,
// one level of detail per quad, what llvmpipe (the project's GPU-style peer) does.
inline constexpr DerivativePrecision kTextureDerivatives = DerivativePrecision::Coarse;

}  // namespace oitref
