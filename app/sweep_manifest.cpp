// Reading a sweep manifest and expanding its jobs (sweep_manifest.h).
#include "sweep_manifest.h"

#include "command_common.h"
#include "printf.h"

#include "raster/limits.h"
#include "scenes/input_file.h"
#include "scenes/json_parse.h"
#include "scenes/scene_loader.h"

#include <charconv>
#include <set>

namespace oitref {

namespace {

using nlohmann::json;

// The keys a manifest may have, each with what it holds (docs/sweeps.md).
const std::set<std::string> kKeys = {"sweep",   "scenes", "strategies", "strategies_per_job",
                                     "options", "frames", "width",      "height",
                                     "threads"};

int integer(const json& doc, const char* key, int fallback, int low, int high,
            const std::string& where) {
    if (!doc.contains(key)) return fallback;
    const json& v = doc[key];
    if (!v.is_number_integer() || v.get<long long>() < low || v.get<long long>() > high)
        throw InputError(strprintf("%s: \"%s\" must be a whole number in %d..%d", where.c_str(),
                                   key, low, high));
    return v.get<int>();
}

std::vector<std::string> strings(const json& v, const std::string& what) {
    if (!v.is_array()) throw InputError(what + " must be a list of strings");
    std::vector<std::string> out;
    for (const json& e : v) {
        if (!e.is_string()) throw InputError(what + " must be a list of strings");
        out.push_back(e.get<std::string>());
    }
    return out;
}

// A scene spec as part of a file name: letters, digits and '-' kept, the rest '_'.
std::string slug(const std::string& text) {
    std::string s;
    for (const char c : text)
        s += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
    return s.substr(0, 40);
}

// The validate flags that the manifest's own keys or the sweep set, refused in an option set.
constexpr std::string_view kReservedFlags[] = {
    "--scene", "--strategy", "--frames",      "--first-frame", "--threads",
    "--width", "--height",   "--json",        "--csv",         "--out",
    "--quiet", "--image",    "--debug-pixel", "--allow-path"};

int digits(std::size_t n) {
    return std::max(4, int(std::to_string(n).size()));
}

}  // namespace

std::string strategyList(const std::vector<std::string>& ids) {
    std::string s;
    for (const std::string& id : ids) {
        if (!s.empty()) s += ',';
        s += id;
    }
    return s;
}

namespace {

// The scene spec a job runs for the manifest's `spec`: a file it names (the whole spec, or its
// part before a ':' and the parameters) is a file named inside the manifest, resolved beside it
// and held to the rule of scenes/input_file.h; a built-in or catalogue name stays as it is.
std::string jobScene(const std::filesystem::path& manifest, const std::string& spec) {
    const std::string where = manifest.string() + ": scene '" + spec + "'";
    std::vector<std::size_t> splits = {spec.size()};
    for (std::size_t colon = spec.rfind(':'); colon != std::string::npos && colon > 0;
         colon = spec.rfind(':', colon - 1))
        splits.push_back(colon);
    bool anyFile = false;
    for (const std::size_t at : splits) {
        const std::string file = spec.substr(0, at);
        if (!namesSceneFile(file)) continue;
        anyFile = true;
        const std::filesystem::path resolved =
            resolveReference(manifest, file, "scene file", where);
        std::error_code ec;
        // A regular file, as the loader takes it: a folder "x:a=1.json" beside a link "x" out
        // passed here and was loaded as x with parameters.
        if (std::filesystem::is_regular_file(resolved, ec)) return resolved.string() + spec.substr(at);
    }
    if (anyFile) throw InputError(where + ": no such scene file beside the manifest");
    return spec;
}

}  // namespace

SweepManifest
readSweepManifest(const std::filesystem::path& file,
                  const std::function<void(const std::vector<std::string>&)>& checkArgs) {
    const std::string where = file.string();
    const json doc = readPlainJsonFile(file, "sweep manifest");
    if (!doc.is_object()) throw InputError(where + ": a manifest is a JSON object");
    for (const auto& [key, value] : doc.items())
        if (!kKeys.contains(key))
            throw InputError(where + ": unknown key \"" + key + "\" (docs/sweeps.md)");
    SweepManifest m;
    m.source = doc;
    if (!doc.contains("sweep") || !doc["sweep"].is_string() ||
        doc["sweep"].get<std::string>().empty())
        throw InputError(where + ": \"sweep\" must name the sweep");
    m.name = doc["sweep"];
    for (const char c : m.name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
            throw InputError(where + ": the sweep's name may hold letters, digits, '-', '_', '.'");
    if (!doc.contains("scenes")) throw InputError(where + ": \"scenes\" is missing");
    m.scenes = strings(doc["scenes"], where + ": \"scenes\"");
    if (m.scenes.empty()) throw InputError(where + ": \"scenes\" is empty");
    for (std::size_t k = 0; k < m.scenes.size(); ++k)
        if (std::find(m.scenes.begin(), m.scenes.begin() + std::ptrdiff_t(k), m.scenes[k]) !=
            m.scenes.begin() + std::ptrdiff_t(k))
            throw InputError(where + ": scene '" + m.scenes[k] + "' is given twice");
    const json strategies = doc.value("strategies", json("all"));
    const std::vector<std::string> listed =
        strategies.is_string() ? std::vector<std::string>{strategies.get<std::string>()}
                               : strings(strategies, where + ": \"strategies\"");
    for (const std::string& spec : listed)
        for (const std::string& id : selectStrategies(spec)) {
            if (std::find(m.strategies.begin(), m.strategies.end(), id) != m.strategies.end())
                throw InputError(where + ": strategy '" + id + "' is given twice");
            m.strategies.push_back(id);
        }
    if (m.strategies.empty()) throw InputError(where + ": \"strategies\" names no strategy");
    m.strategiesPerJob = integer(doc, "strategies_per_job", 0, 0, 1000, where);
    m.frames = integer(doc, "frames", 1, 1, 100000, where);
    m.width = integer(doc, "width", 0, 1, limits::kMaxViewport, where);
    m.height = integer(doc, "height", 0, 1, limits::kMaxViewport, where);
    m.threads = integer(doc, "threads", 1, 0, 1024, where);
    if (doc.contains("options")) {
        if (!doc["options"].is_array() || doc["options"].empty())
            throw InputError(where + ": \"options\" must be a non-empty list of option lists");
        for (std::size_t k = 0; k < doc["options"].size(); ++k)
            m.optionSets.push_back(
                strings(doc["options"][k], strprintf("%s: \"options\"[%zu]", where.c_str(), k)));
    } else {
        m.optionSets.push_back({});
    }
    for (std::size_t k = 0; k < m.optionSets.size(); ++k)
        for (const std::string& word : m.optionSets[k])
            for (const std::string_view flag : kReservedFlags)
                if (word == flag || word.rfind(std::string(flag) + "=", 0) == 0)
                    throw InputError(strprintf("%s: \"options\"[%zu] sets %s, which the manifest's "
                                               "keys or the sweep set",
                                               where.c_str(), k, std::string(flag).c_str()));
    for (const std::string& scene : m.scenes) {
        m.sceneArgs.push_back(jobScene(file, scene));
        int frames = 0;
        try {
            frames = loadScene(m.sceneArgs.back()).frameCount();
        } catch (const std::exception& e) {
            throw InputError(where + ": scene '" + scene + "': " + e.what());
        }
        m.sceneFrames.push_back(std::min(frames, m.frames));
    }
    // Every job's command line through validate's own parser, before any job runs.
    for (const SweepJob& job : expandJobs(m)) try {
            checkArgs(job.validateArgs);
        } catch (const InputError& e) {
            throw InputError(where + ": job " + job.id + ": " + e.what());
        }
    return m;
}

std::vector<SweepJob> expandJobs(const SweepManifest& m) {
    std::vector<std::vector<std::string>> groups;
    const std::size_t per =
        m.strategiesPerJob > 0 ? std::size_t(m.strategiesPerJob) : m.strategies.size();
    for (std::size_t k = 0; k < m.strategies.size(); k += per)
        groups.emplace_back(m.strategies.begin() + std::ptrdiff_t(k),
                            m.strategies.begin() +
                                std::ptrdiff_t(std::min(k + per, m.strategies.size())));
    std::vector<SweepJob> jobs;
    std::size_t count = 0;
    int mostFrames = 0;
    for (std::size_t s = 0; s < m.scenes.size(); ++s) {
        count += m.optionSets.size() * std::size_t(m.sceneFrames[s]) * groups.size();
        mostFrames = std::max(mostFrames, m.sceneFrames[s]);
    }
    const int indexDigits = digits(count - 1), frameDigits = digits(std::size_t(mostFrames) - 1);
    for (std::size_t s = 0; s < m.scenes.size(); ++s)
        for (std::size_t o = 0; o < m.optionSets.size(); ++o)
            for (int f = 0; f < m.sceneFrames[s]; ++f)
                for (std::size_t g = 0; g < groups.size(); ++g) {
                    SweepJob j;
                    j.index = int(jobs.size());
                    j.scene = m.scenes[s];
                    j.sceneIndex = int(s);
                    j.optionSet = int(o);
                    j.frame = f;
                    j.group = int(g);
                    j.strategies = groups[g];
                    j.id = strprintf("%0*d-%s-o%zu-f%0*d-g%zu", indexDigits, j.index,
                                     slug(j.scene).c_str(), o, frameDigits, f, g);
                    j.validateArgs = {"--scene",       m.sceneArgs[s],
                                      "--strategy",    strategyList(j.strategies),
                                      "--first-frame", std::to_string(f),
                                      "--frames",      "1",
                                      "--threads",     std::to_string(m.threads)};
                    if (m.width > 0)
                        j.validateArgs.insert(j.validateArgs.end(),
                                              {"--width", std::to_string(m.width)});
                    if (m.height > 0)
                        j.validateArgs.insert(j.validateArgs.end(),
                                              {"--height", std::to_string(m.height)});
                    j.validateArgs.insert(j.validateArgs.end(), m.optionSets[o].begin(),
                                          m.optionSets[o].end());
                    jobs.push_back(std::move(j));
                }
    return jobs;
}

std::pair<int, int> parseShard(const std::string& text) {
    const std::size_t slash = text.find('/');
    int i = 0, n = 0;
    const auto whole = [](std::string_view s, int& v) {
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        return ec == std::errc() && end == s.data() + s.size();
    };
    if (slash == std::string::npos || !whole(std::string_view(text).substr(0, slash), i) ||
        !whole(std::string_view(text).substr(slash + 1), n) || n < 1 || i < 1 || i > n)
        throw InputError("--shard " + text + ": expected i/n with 1 <= i <= n");
    return {i, n};
}

}  // namespace oitref
