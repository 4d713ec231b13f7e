// The depth that strategies which bucket or warp depth see, in [0, 1]: the logarithm of the view
// distance across the depth range of the scene in view under a perspective projection (the
// warp of MBOIT's code and of PixelSyncOIT's depth buckets, which give each doubling of
// distance the same share, over the range PixelSyncOIT takes from the scene's bounds); the view
// distance itself across that range under an orthographic one; window depth under any other.
// A function of window depth alone, so that it never contradicts the depth order.
#pragma once

#include "raster/projection.h"

namespace oitref {

class DepthWarp {
public:
    DepthWarp() = default;  // window depth itself
    // `nearest` and `farthest`: the view distances the scene in view spans (FrameSettings).
    DepthWarp(const ProjectionDepth& projection, double nearest, double farthest);

    // In [0, 1] for window depths in [0, 1].
    float operator()(float windowDepth) const;

private:
    ProjectionDepth::Kind kind_ = ProjectionDepth::Kind::Other;
    double near_ = 0.0, far_ = 0.0;      // the camera's planes
    double offset_ = 0.0, scale_ = 0.0;  // u = (g(distance) - offset) scale, g = log or identity
};

}  // namespace oitref
