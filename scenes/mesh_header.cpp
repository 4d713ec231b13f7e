// Mesh file headers (mesh_header.h).
#include "mesh_header.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <string>

namespace oitref {

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// A count is a decimal token; anything else makes the header unreadable here.
std::optional<std::uint64_t> count(const std::string& token) {
    if (token.empty() || token.size() > 19 ||
        !std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    return std::stoull(token);
}

// OFF: "OFF" (or COFF, NOFF, ...), then vertex, face and edge counts; every vertex takes at
// least "0 0 0\n" and every face "3 0 0 0\n" in the ASCII form.
std::optional<DeclaredCounts> off(std::istream& in) {
    std::string magic;
    in >> magic;
    if (magic.size() < 3 || lower(magic.substr(magic.size() - 3)) != "off") return std::nullopt;
    std::string v, f;
    in >> v >> f;
    const auto nv = count(v), nf = count(f);
    if (!nv || !nf) return std::nullopt;
    return DeclaredCounts{*nv, *nf, *nv * 6 + *nf * 8};
}

std::uint64_t typeBytes(const std::string& type) {
    const std::string t = lower(type);
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "double" || t == "float64") return 8;
    return 4;
}

// PLY: "element NAME COUNT" lines followed by their properties, up to end_header; binary
// vertices take their properties' sizes, ASCII ones at least two bytes per property, and a face
// at least its count byte and three indices.
std::optional<DeclaredCounts> ply(std::istream& in) {
    std::string line;
    if (!std::getline(in, line) || lower(line).rfind("ply", 0) != 0) return std::nullopt;
    bool binary = false;
    DeclaredCounts d;
    std::string element;
    std::uint64_t elementCount = 0, vertexBytes = 0;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "format") {
            std::string format;
            words >> format;
            binary = format != "ascii";
        } else if (keyword == "element") {
            std::string n;
            words >> element >> n;
            const auto c = count(n);
            if (!c) return std::nullopt;
            elementCount = *c;
            if (element == "vertex") d.vertices = elementCount;
            if (element == "face") d.faces = elementCount;
        } else if (keyword == "property" && element == "vertex") {
            std::string type;
            words >> type;
            vertexBytes += binary ? typeBytes(type) : 2;
        } else if (keyword == "end_header") {
            d.minimumBytes = d.vertices * vertexBytes + d.faces * (binary ? 13 : 8);
            return d;
        }
    }
    return std::nullopt;
}

// Binary STL: an 80-byte header, a 32-bit triangle count, 50 bytes per triangle. (An ASCII STL
// starts with "solid" and has no count.)
std::optional<DeclaredCounts> stl(std::istream& in) {
    char header[84];
    if (!in.read(header, sizeof(header))) return std::nullopt;
    if (lower(std::string(header, 5)) == "solid") return std::nullopt;
    const auto* b = reinterpret_cast<const unsigned char*>(header + 80);
    const std::uint64_t n = std::uint64_t(b[0]) | std::uint64_t(b[1]) << 8 |
                            std::uint64_t(b[2]) << 16 | std::uint64_t(b[3]) << 24;
    return DeclaredCounts{3 * n, n, 84 + 50 * n};
}

}  // namespace

std::optional<DeclaredCounts> declaredCounts(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    const std::string ext = lower(file.extension().string());
    if (ext == ".off") return off(in);
    if (ext == ".ply") return ply(in);
    if (ext == ".stl") return stl(in);
    return std::nullopt;
}

}  // namespace oitref
