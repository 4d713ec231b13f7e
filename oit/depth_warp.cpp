// The depth warp from window depth, over the scene's depth range (depth_warp.h).
#include "depth_warp.h"

#include <algorithm>
#include <cmath>

namespace oitref {

DepthWarp::DepthWarp(const ProjectionDepth& p, double nearest, double farthest)
    : kind_(p.kind), near_(p.nearDistance), far_(p.farDistance) {
    using Kind = ProjectionDepth::Kind;
    const bool planes = far_ > near_ && (kind_ == Kind::Orthographic || near_ > 0.0);
    if (!planes) {
        kind_ = Kind::Other;
        return;
    }
    // The scene's range, within the planes; the planes themselves where it is empty.
    const double lo = std::clamp(nearest, near_, far_), hi = std::clamp(farthest, near_, far_);
    const bool range = hi > lo && std::isfinite(hi);
    if (!range && std::isinf(far_)) {  // nothing finite to warp across
        kind_ = Kind::Other;
        return;
    }
    if (kind_ == Kind::Perspective) {
        offset_ = std::log(range ? lo : near_);
        scale_ = 1.0 / (std::log(range ? hi : far_) - offset_);
    } else if (kind_ == Kind::Orthographic) {
        offset_ = range ? lo : near_;
        scale_ = 1.0 / ((range ? hi : far_) - offset_);
    }
}

float DepthWarp::operator()(float windowDepth) const {
    const double w = windowDepth > 0.0f ? std::min(double(windowDepth), 1.0) : 0.0;  // NaN: 0
    double u = w;
    if (kind_ == ProjectionDepth::Kind::Perspective) {
        // A perspective projection's window depth at view distance d is f (d - n) / ((f - n) d),
        // n / (1 - w) with the far plane at infinity.
        const double distance =
            std::isinf(far_) ? near_ / (1.0 - w) : far_ * near_ / (far_ - w * (far_ - near_));
        u = (std::log(distance) - offset_) * scale_;
    } else if (kind_ == ProjectionDepth::Kind::Orthographic) {
        u = (near_ + w * (far_ - near_) - offset_) * scale_;
    }
    return float(std::clamp(u, 0.0, 1.0));
}

}  // namespace oitref
