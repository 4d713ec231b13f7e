// Conservative covers: the window-space triangle the ground truth hands Embree for each set-up
// triangle. A cover contains every pixel centre its triangle can own, each at least
// cover::kMargin inside every one of its edges, and its vertices lie on the sub-pixel grid in a
// box around the viewport. With those three properties Embree's float ray-triangle test cannot
// miss an owned centre (the bound is derived in docs/reference.md "Why no owned pixel centre can
// be missed"), so the search for candidates is conservative by construction and the fill rule
// alone decides ownership.
#pragma once

#include "raster/triangle_setup.h"

#include <array>
#include <cstdint>

namespace oitref {

namespace cover {

// Every pixel centre a set-up triangle owns lies at least this far (sub-pixels) inside each
// edge of its cover; Embree's edge tests need 2.65 (docs/reference.md).
inline constexpr double kMargin = 4.0;

// Cover vertices lie within this many sub-pixels of the viewport centre, on each axis: then the
// vertex coordinates, their differences from any pixel centre, and the cover's edge vectors
// are exact in float, which the bound relies on.
inline constexpr std::int64_t kRange = std::int64_t{1} << 23;

}  // namespace cover

struct CoverTriangle {
    // How the cover was built (the smallest that verifies is kept):
    enum class Kind : std::uint8_t {
        Inflated,  // the triangle scaled about its incentre, edges moved out by the margin
        Strip,     // a triangle around the region's bounding rectangle along its longest edge
        Box,       // a right triangle around the region's axis-aligned bounding box
    };
    std::array<std::int32_t, 3> x{}, y{};  // vertices in sub-pixels
    Kind kind = Kind::Box;
};

// The cover of set-up triangle `t` (whose bounding box holds a pixel centre of the viewport) for
// a width x height viewport. Throws std::logic_error if none verifies, which the construction
// rules out (the box cover always does).
CoverTriangle coverTriangle(const SetupTriangle& t, int width, int height);

}  // namespace oitref
