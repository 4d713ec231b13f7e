// The generators' JSON readers and their table (generator_reader.h).
#include "generator_reader.h"

#include "memory_budget.h"

#include "raster/limits.h"

#include <cstdio>
#include <limits>
#include <optional>

namespace oitref {

namespace {

constexpr int kMaxSegments = 4096;

// What rendering keeps per triangle, about: the set-up triangle (~280 B), its share of clip
// vertices and of the mesh, tile lists, and for the ground truth its cover and BVH node share.
constexpr std::uint64_t kBytesPerTriangle = 512;

}  // namespace

void checkTriangles(const JsonReader& r, std::uint64_t triangles, const std::string& what) {
    const std::uint64_t bytes = memoryAvailable();
    const std::uint64_t budget =
        std::min<std::uint64_t>(bytes / kBytesPerTriangle, limits::kMaxTriangles);
    if (triangles <= budget) return;
    const auto gib = [](double b) {
        char text[32];
        std::snprintf(text, sizeof text, "%.1f", b / double(std::uint64_t{1} << 30));
        return std::string(text);
    };
    r.fail(what + " makes " + std::to_string(triangles) + " triangles, about " +
           gib(double(triangles) * double(kBytesPerTriangle)) + " GiB to render (" +
           std::to_string(kBytesPerTriangle) + " B each), more than the " + gib(double(bytes)) +
           " GiB of memory available allow (" + std::to_string(budget) + " triangles)");
}

namespace {

std::uint64_t seed(JsonReader& r) {
    return std::uint64_t(r.integer("seed", 1, 0, std::numeric_limits<int>::max()));
}

std::vector<GeneratedPart> single(Mesh mesh) {
    std::vector<GeneratedPart> parts(1);
    parts[0].mesh = std::move(mesh);
    return parts;
}

std::vector<GeneratedPart> readQuad(JsonReader& r) {
    const std::optional<JsonReader> size = r.find("size");
    return single(quadMesh(size ? (size->isNumber() ? glm::vec2(size->number()) : size->vec<2>())
                                : glm::vec2(1.0f)));
}

std::vector<GeneratedPart> readBox(JsonReader& r) {
    const std::optional<JsonReader> size = r.find("size");
    return single(boxMesh(size ? size->vec3OrNumber() : glm::vec3(1.0f)));
}

std::vector<GeneratedPart> readSphere(JsonReader& r) {
    const float radius = r.positive("radius", 1.0f);
    const int lat = r.integer("lat_segments", 16, 2, kMaxSegments);
    const int lon = r.integer("lon_segments", 32, 3, kMaxSegments);
    checkTriangles(r, 2ull * std::uint64_t(lat) * std::uint64_t(lon), "the sphere");
    return single(sphereMesh(radius, lat, lon));
}

std::vector<GeneratedPart> readTube(JsonReader& r) {
    JsonReader points = r.at("points");
    std::vector<glm::vec3> polyline;
    for (std::size_t i = 0; i < points.size(); ++i) polyline.push_back(points.element(i).vec<3>());
    const float radius = r.positive("radius", 0.05f);
    const int sides = r.integer("sides", 8, 3, kMaxSegments);
    checkTriangles(r, 2ull * polyline.size() * std::uint64_t(sides), "the tube");
    return single(tubeMesh(polyline, radius, sides));
}

std::vector<GeneratedPart> readHairball(JsonReader& r) {
    const std::uint64_t s = seed(r);
    const int count = r.integer("count", 1000, 1, kMaxGeneratorCount);
    const float radius = r.positive("radius", 1.0f);
    const float tubeRadius = r.positive("tube_radius", 0.005f);
    const int segments = r.integer("segments", 8, 1, kMaxSegments);
    const int sides = r.integer("sides", 4, 3, kMaxSegments);
    checkTriangles(r, 2ull * std::uint64_t(count) * std::uint64_t(segments) * std::uint64_t(sides),
                   "the hairball (" + std::to_string(count) + " tubes of " +
                       std::to_string(segments) + " segments and " + std::to_string(sides) +
                       " sides)");
    return single(hairballMesh(s, count, radius, tubeRadius, segments, sides));
}

std::vector<GeneratedPart> readCyclicTriangles(JsonReader& r) {
    const float size = r.positive("size", 2.0f);
    const float depth = r.positive("depth", 0.2f);
    return cyclicTrianglesParts(size, depth);
}

std::vector<GeneratedPart> readSoup(JsonReader& r) {
    const std::uint64_t s = seed(r);
    const int count = r.integer("count", 1000, 1, kMaxGeneratorCount);
    const float extent = r.positive("extent", 1.0f);
    const float size = r.positive("size", 0.3f);
    const std::optional<JsonReader> lo = r.find("alpha_min");
    const std::optional<JsonReader> hi = r.find("alpha_max");
    const float alphaMin = lo ? lo->unitInterval() : 0.2f;
    const float alphaMax = hi ? hi->unitInterval() : 0.8f;
    if (alphaMin > alphaMax) r.fail("alpha_min is greater than alpha_max");
    checkTriangles(r, std::uint64_t(count), "the soup");
    return soupParts(s, count, extent, size, alphaMin, alphaMax);
}

}  // namespace

std::vector<GeneratedPart> readPlanes(JsonReader& r) {
    const int n = r.integer("n", 16, 1, kMaxGeneratorCount);
    checkTriangles(r, 2ull * std::uint64_t(n), "the " + std::to_string(n) + " planes");
    const std::optional<JsonReader> a = r.find("alpha");
    const std::string order = r.string("order", "b2f");
    if (order != "b2f" && order != "f2b") r.at("order").fail("expected \"b2f\" or \"f2b\"");
    return planesParts(n, a ? a->unitInterval() : 0.5f, order == "b2f");
}

namespace {

struct GeneratorRow {
    std::string_view name;
    GeneratorRead read;
};

constexpr GeneratorRow kGenerators[] = {
    {"quad", readQuad}, {"box", readBox},           {"sphere", readSphere},
    {"tube", readTube}, {"hairball", readHairball}, {"cyclic-triangles", readCyclicTriangles},
    {"soup", readSoup}, {"planes", readPlanes},
};

}  // namespace

GeneratorRead findGenerator(std::string_view name) {
    for (const GeneratorRow& row : kGenerators)
        if (row.name == name) return row.read;
    return nullptr;
}

std::string generatorNames() {
    std::string names;
    for (const GeneratorRow& row : kGenerators)
        names += (names.empty() ? "" : ", ") + std::string(row.name);
    return names;
}

}  // namespace oitref
