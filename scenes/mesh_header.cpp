// Mesh file headers (mesh_header.h).
#include "mesh_header.h"

#include "scene_error.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>
#include <string>

namespace oitref {

namespace {

// A header is read from the first MiB of the file only: no header of these formats is longer.
constexpr std::size_t kHeaderBytes = 1 << 20;

struct DeclaredCounts {
    std::uint64_t vertices = 0, faces = 0;
    std::uint64_t minimumBytes = 0;  // the least the file must hold for them
};

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The line as it can be quoted in a message: control and other bytes become '?'.
std::string printable(std::string s) {
    for (char& ch : s)
        if (ch < ' ' || ch > '~') ch = '?';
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
    // Assimp reads a count's leading digits and ignores what follows them ("6[[[[" is 6).
    const auto digits = [](const std::string& token) {
        return token.substr(0, token.find_first_not_of("0123456789"));
    };
    const auto nv = count(digits(v)), nf = count(digits(f));
    if (!nv || !nf) return std::nullopt;
    return DeclaredCounts{*nv, *nf, *nv * 6 + *nf * 8};
}

// The bytes of a PLY scalar type; nothing for a name that is not one.
std::optional<std::uint64_t> typeBytes(const std::string& type) {
    const std::string t = lower(type);
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" ||
        t == "float32")
        return 4;
    if (t == "double" || t == "float64") return 8;
    return std::nullopt;
}

// PLY: "element NAME COUNT" lines followed by their properties, up to end_header; binary
// vertices take their properties' sizes, ASCII ones at least two bytes per property, and a face
// at least its count byte and three indices. Lines of the format's keywords must be well formed,
// and the header must end in a line "end_header" with its line break: Assimp 5.2 reads some
// malformed headers forever, or past its buffer (the fuzz regressions ply-*). Other lines are
// skipped, as Assimp does (Blender 2.47 wrote its banner without "comment": Wuson.ply).
std::optional<DeclaredCounts> ply(std::istream& in, const std::string& name) {
    std::string line;
    if (!std::getline(in, line) || lower(line).rfind("ply", 0) != 0) return std::nullopt;
    bool binary = false;
    DeclaredCounts d;
    std::string element;
    std::uint64_t vertexBytes = 0;
    for (int number = 2; std::getline(in, line); ++number) {
        const auto malformed = [&] {
            return SceneError(name + ": PLY header line " + std::to_string(number) +
                              " is malformed: \"" + printable(line.substr(0, 40)) + "\"");
        };
        std::istringstream words(line);
        std::string keyword, a, b, c, d4, rest;
        words >> keyword;
        if (keyword != "format" && keyword != "element" && keyword != "property" &&
            keyword != "end_header")
            continue;
        words >> a >> b >> c >> d4;
        if (words >> rest) throw malformed();
        if (a == "list" && keyword == "property") {
            if (element.empty() || !typeBytes(b) || !typeBytes(c) || d4.empty()) throw malformed();
            continue;
        }
        if (!d4.empty()) throw malformed();
        if (keyword == "format") {
            if (a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian")
                throw malformed();
            if (b.empty() || !c.empty()) throw malformed();
            binary = a != "ascii";
        } else if (keyword == "element") {
            const auto n = count(b);
            if (a.empty() || !n || !c.empty()) throw malformed();
            element = a;
            if (element == "vertex") d.vertices = *n;
            if (element == "face") d.faces = *n;
        } else if (keyword == "property") {
            const auto bytes = typeBytes(a);
            if (element.empty() || !bytes || b.empty() || !c.empty()) throw malformed();
            if (element == "vertex") vertexBytes += binary ? *bytes : 2;
        } else if (keyword == "end_header") {
            if (!a.empty() || in.eof()) throw malformed();
            d.minimumBytes = d.vertices * vertexBytes + d.faces * (binary ? 13 : 8);
            return d;
        }
    }
    throw SceneError(name + ": the PLY header does not end in an end_header line (within the "
                            "file's first MiB)");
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

// Nothing for other formats, or a header it cannot read.
std::optional<DeclaredCounts>
declaredCounts(std::string_view bytes, const std::filesystem::path& file, const std::string& name) {
    std::istringstream in{std::string(bytes.substr(0, kHeaderBytes))};
    const std::string ext = lower(file.extension().string());
    if (ext == ".off") return off(in);
    if (ext == ".ply") return ply(in, name);
    if (ext == ".stl") return stl(in);
    return std::nullopt;
}

}  // namespace

void checkMeshHeader(std::string_view bytes, const std::filesystem::path& file,
                     const std::string& name) {
    const std::optional<DeclaredCounts> d = declaredCounts(bytes, file, name);
    const std::uint64_t size = bytes.size();
    if (d && d->minimumBytes > size)
        throw SceneError(name + ": the header declares " + std::to_string(d->vertices) +
                         " vertices and " + std::to_string(d->faces) +
                         " faces, which take at least " + std::to_string(d->minimumBytes) +
                         " bytes; the file has " + std::to_string(size));
}

}  // namespace oitref
