// Procedural geometry: the meshes and multi-part groups that scene files and built-in scenes
// name as generators (docs/scene-format.md "Generators"). Pure functions of their parameters;
// the random ones draw from their own seeded generator, so a seed gives the same geometry on
// every platform and run.
#pragma once

#include "raster/mesh.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace oitref {

// One part of a generator that expands into several objects; colour and alpha, when set,
// override the object's material for this part.
struct GeneratedPart {
    std::string suffix;  // appended to the object's name, e.g. "[3]"
    Mesh mesh;
    std::optional<glm::vec3> color;
    std::optional<float> alpha;
};

// "[i]": the suffix of part i's name.
std::string indexSuffix(int i);

// A `size.x` by `size.y` rectangle in the z = 0 plane, centred, facing +z; uvs in [0, 1].
Mesh quadMesh(glm::vec2 size);
// An axis-aligned box centred at the origin, faces outward; flat normals (none stored).
Mesh boxMesh(glm::vec3 size);
// A UV sphere: `latSegments` rings from pole to pole, `lonSegments` around; smooth normals.
Mesh sphereMesh(float radius, int latSegments, int lonSegments);
// A tube of `sides` facets around a polyline (open ends), with frames transported along it so
// that it does not twist; smooth normals. Needs at least two distinct points.
Mesh tubeMesh(std::span<const glm::vec3> polyline, float radius, int sides);
// `count` thin tubes, each a random walk of `segments` steps inside a sphere of `radius`, all
// in one mesh: a stand-in for seed 000's Hairball (100+ layers in the middle).
Mesh hairballMesh(std::uint64_t seed, int count, float radius, float tubeRadius, int segments,
                  int sides);

// Seed 002 §4.5: four long triangles in a pinwheel, each in front of the next where they cross
// and behind the previous, so that no order of the four is right everywhere. In the z = 0
// plane give or take `depth`, `size` across, facing +z; coloured green, red, blue, yellow so
// that yellow overlaps blue, blue red, red green and green yellow.
std::vector<GeneratedPart> cyclicTrianglesParts(float size, float depth);

// `count` random triangles with centres in the cube [-extent, extent]^3, edges up to `size`,
// each its own part with a random colour and an alpha in [alphaMin, alphaMax].
std::vector<GeneratedPart> soupParts(std::uint64_t seed, int count, float extent, float size,
                                     float alphaMin, float alphaMax);

// `planes` (docs/scene-format.md "Built-in scenes"): quad i covers the NDC square at z_i = -0.9
// + 1.8 (i + 0.5) / n, colour
// ((37i mod 101), (53i mod 101), (71i mod 101)) / 100, alpha `alpha`; parts in draw order,
// i = n-1 ... 0 for back-to-front, 0 ... n-1 for front-to-back. Counter-clockwise in NDC.
std::vector<GeneratedPart> planesParts(int n, float alpha, bool backToFront);
float planeDepth(int i, int n);
glm::vec3 planeColor(int i);

// The look of copy i of `count` for the `copies` generator (seed 002 §5.1): shifted by
// i * offset, colour from `from` (i = 0) to `to` (i = count - 1) linearly.
struct CopyLook {
    glm::vec3 offset;
    glm::vec3 color;
};
std::vector<CopyLook> copyLooks(int count, glm::vec3 offset, glm::vec3 from, glm::vec3 to);

}  // namespace oitref
