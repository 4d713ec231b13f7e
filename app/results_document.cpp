// Reading a results document back (results_document.h): the schema and its version checked on
// reading, and the shape of the lists, sizes, counts and file maps checked apart.
#include "results_document.h"

#include "exit_status.h"
#include "printf.h"
#include "validate_results.h"

#include "raster/limits.h"
#include "scenes/json_parse.h"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace oitref {

namespace fs = std::filesystem;
using nlohmann::json;

json readResults(const fs::path& file) {
    const json doc = readPlainJsonFile(file, "results file");
    const auto at = [&](const char* key) {
        return doc.is_object() && doc.contains(key) ? doc[key] : json();
    };
    if (at("schema") != "oitref-results")
        throw InputError(file.string() + ": not an oitref results document (validate --json)");
    if (at("schema_version") != kResultsSchemaVersion)
        throw InputError(strprintf("%s: results schema version %s; this oitref reads version %d",
                                   file.c_str(), at("schema_version").dump().c_str(),
                                   kResultsSchemaVersion));
    return doc;
}

void checkShape(const json& doc) {
    const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
    const auto count = [&](const json& v, const char* what, std::int64_t high) {
        if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > high)
            fail(strprintf("%s is %s, not a whole number in 0..%lld", what, v.dump().c_str(),
                           (long long)high));
        return v.get<std::int64_t>();
    };
    const auto files = [&](const json& v) {
        if (!v.is_object()) fail("a \"files\" is not an object");
        for (const auto& [role, name] : v.items())
            if (!name.is_string()) fail("the file of role " + role + " is not a name");
    };
    const json& scene = doc.at("scene");
    if (count(scene.at("width"), "scene.width", limits::kMaxViewport) < 1 ||
        count(scene.at("height"), "scene.height", limits::kMaxViewport) < 1)
        fail("the scene has no pixel");
    const std::int64_t frames = count(scene.at("frames"), "scene.frames", 1 << 20);
    count(scene.at("first_frame"), "scene.first_frame", 1 << 20);
    if (!doc.at("command").is_array()) fail("\"command\" is not a list");
    for (const json& a : doc.at("command"))
        if (!a.is_string()) fail("\"command\" holds something other than words");
    if (std::int64_t(doc.at("truth").size()) != frames)
        fail(strprintf("%zu truth frames for scene.frames %lld", doc.at("truth").size(),
                       (long long)frames));
    for (const json& t : doc.at("truth")) files(t.at("files"));
    for (const json& s : doc.at("strategies")) {
        if (std::int64_t(s.at("frames").size()) != frames)
            fail(strprintf("strategy %s has %zu frames for scene.frames %lld",
                           s.at("id").dump().c_str(), s.at("frames").size(), (long long)frames));
        for (const json& f : s.at("frames")) {
            files(f.at("files"));
            count(f.at("verdict").at("over_bound"), "over_bound", INT64_MAX);
            count(f.at("strategy_buffer_bytes"), "strategy_buffer_bytes", INT64_MAX);
        }
    }
    for (const json& i : doc.at("images")) {
        files(i.at("files"));
        count(i.at("error").at("pixels_over_tolerance"), "pixels_over_tolerance", INT64_MAX);
    }
}

}  // namespace oitref
