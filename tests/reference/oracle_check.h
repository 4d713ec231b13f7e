// The ground truth checked against the brute-force oracle, pixel by pixel: the same surfaces
// (draw, primitive), each at the oracle's exact depth within the float rounding of the depth
// plane, in an order the exact depths allow, with the oracle's colours, composited to the
// oracle's value within the float rounding of a composite (oit/tolerance.h), and the same
// edge-ambiguous mask. Every pixel is compared, edge-ambiguous ones included.
#pragma once

#include "tests/reference/oracle.h"

#include "reference/reference_renderer.h"
#include "scenes/scene.h"

#include <optional>
#include <string>

namespace oitref::test {

// What the colours of a scene's surfaces depend on, which sets how far the reference's float
// and the oracle's double may round apart: nothing but the material (Constant), interpolated
// attributes through the lighting (Lit), or texture samples at interpolated coordinates too
// (Textured).
enum class Shading { Constant, Lit, Textured };
Shading shadingOf(const Scene& scene);

// What differs at pixel i, if anything. The reference must have been rendered with
// ReferenceOptions::recordSurfaces. `worstRelative` collects the largest composite error
// relative to the magnitude that enters the composite.
std::optional<std::string> comparePixel(const ReferenceResult& ref, const OracleResult& oracle,
                                        std::size_t i, const glm::dvec4& background,
                                        Shading shading, double& worstRelative);

}  // namespace oitref::test
