// The JSON readers of the generators (docs/scene-format.md "Generators"): each reads its
// parameters from a mesh object, with their bounds, and refuses geometry the memory available
// cannot render before generating it. One table, so a new generator is one function and one row.
#pragma once

#include "generators.h"
#include "json_reader.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

// Bounds generator counts: a typo, not a request for RAM.
inline constexpr int kMaxGeneratorCount = 10'000'000;

// Refuses, naming `r`, geometry of more triangles than the memory available can render, by an
// estimate of the bytes rendering keeps per triangle.
void checkTriangles(const JsonReader& r, std::uint64_t triangles, const std::string& what);

using GeneratorRead = std::vector<GeneratedPart> (*)(JsonReader&);

// The reader of the generator of that name; nullptr when there is none.
GeneratorRead findGenerator(std::string_view name);

// "quad, box, ...": every generator's name, for messages.
std::string generatorNames();

// `planes` (n, alpha, order), also the built-in scene's reader.
std::vector<GeneratedPart> readPlanes(JsonReader& r);

}  // namespace oitref
