// Image comparison as a test primitive: per-channel error figures and the worst pixel, so that
// a failing check prints where and by how much.
#pragma once

#include "raster/image.h"

#include <glm/glm.hpp>

#include <functional>
#include <iosfwd>

namespace oitref::test {

struct ImageDiff {
    double maxAbs = 0, meanAbs = 0;
    int worstX = -1, worstY = -1;
    glm::dvec4 worstActual{0.0}, worstExpected{0.0};
};

// Compares every pixel's RGBA with expected(x, y).
ImageDiff compareImage(const Image& actual, const std::function<glm::dvec4(int, int)>& expected);

std::ostream& operator<<(std::ostream& os, const ImageDiff& d);

}  // namespace oitref::test
