// Families of small adversarial scenes for the ground truth's property tests, each scene made
// from a family and a seed alone (SplitMix64, no <random> distributions: the same scenes with
// every compiler): random soups; meshes whose edges and vertices lie exactly on pixel centres
// and half sub-pixels (grids, fans, strips under orthographic and perspective cameras);
// boundary edges; slivers and sub-pixel triangles; triangles across the near and far planes and
// far into the guard band; coincident surfaces; more than 64 layers; odd resolutions.
#pragma once

#include "scenes/scene.h"

#include <cstdint>
#include <span>
#include <string_view>

namespace oitref::test {

struct SceneFamily {
    std::string_view name;
    std::string_view stresses;  // what the family is built to break
    int scenes;                 // how many seeds a CI run checks
    Scene (*make)(std::uint64_t seed);
};

std::span<const SceneFamily> sceneFamilies();

}  // namespace oitref::test
