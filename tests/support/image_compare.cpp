// Per-pixel RGBA comparison with expected values, and printing the worst pixel (image_compare.h).
#include "image_compare.h"

#include <cmath>
#include <ostream>

namespace oitref::test {

ImageDiff compareImage(const Image& actual, const std::function<glm::dvec4(int, int)>& expected) {
    ImageDiff d;
    double sum = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const glm::dvec4 a(actual.at(x, y)), e = expected(x, y);
            for (int k = 0; k < 4; ++k) {
                const double err = std::abs(a[k] - e[k]);
                sum += err;
                if (err > d.maxAbs) {
                    d.maxAbs = err;
                    d.worstX = x;
                    d.worstY = y;
                    d.worstActual = a;
                    d.worstExpected = e;
                }
            }
        }
    d.meanAbs = sum / (4.0 * actual.width * actual.height);
    return d;
}

std::ostream& operator<<(std::ostream& os, const ImageDiff& d) {
    const auto v = [&](const glm::dvec4& c) {
        os << "(" << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ")";
    };
    os << "max abs " << d.maxAbs << ", mean abs " << d.meanAbs << ", worst at (" << d.worstX << ", "
       << d.worstY << "): got ";
    v(d.worstActual);
    os << " expected ";
    v(d.worstExpected);
    return os;
}

}  // namespace oitref::test
