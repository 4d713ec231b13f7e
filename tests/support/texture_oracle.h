// A texture sampler written from the Vulkan specification's "Image Operations" chapter for the
// tests, sharing no sampling code with shading/texture.h: wrapping by periodic reflection, the
// LOD in double, level selection and filtering with double weights. It reads the texels of each
// level through Texture::texel (the texture's own conversion and mip chain), which
// texture_test.cpp checks on their own against the specification's conversions and box filter. The
// texture unit test checks the sampler against it, and the scene oracle (tests/reference/oracle.h)
// samples textured materials with it.
#pragma once

#include "shading/texture.h"

#include <glm/glm.hpp>

#include <vector>

namespace oitref::test {

double decodeSrgb(int code);

// A level as the oracle keeps it: decoded RGBA in double.
struct OracleLevel {
    int w = 0, h = 0;
    std::vector<glm::dvec4> texels;
    glm::dvec4 at(int i, int j) const {
        return texels[std::size_t(j) * std::size_t(w) + std::size_t(i)];
    }
};

// The levels of `t` (its own chain, read texel by texel through Texture::texel).
std::vector<OracleLevel> oracleLevels(const Texture& t);

// Wrapping by periodic reflection: the integer coordinate reduced into one period.
int oracleWrap(double i, int size, WrapMode mode);

// One level filtered at (s, t), the texel coordinate as the shader's float arithmetic gives it.
glm::dvec4 oracleFilter(const OracleLevel& l, const Sampler& s, glm::vec2 st, TexelFilter f);

// The LOD of the specification's isotropic scale factor, in double.
double oracleLod(const OracleLevel& base, const Sampler& s, glm::vec2 dx, glm::vec2 dy);

// The filtered sample at lambda. `skip` is set where lambda lies so close to a decision
// (magnification at 0, a nearest level's rounding at k + 0.5) that float and double may
// decide differently.
glm::dvec4 oracleSample(const std::vector<OracleLevel>& levels, const Sampler& s, glm::vec2 st,
                        double lambda, bool& skip);

}  // namespace oitref::test
