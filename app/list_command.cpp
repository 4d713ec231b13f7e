// `oitref list` (list_command.h): the scene listing and the strategy registry, as text or JSON.
#include "list_command.h"

#include "printf.h"

#include "oit/registry.h"
#include "scenes/scene_loader.h"

#include <nlohmann/json.hpp>

#include <ostream>

namespace oitref {

void printList(std::ostream& out) {
    out << "scenes:\n";
    for (const SceneListing& s : listScenes())
        out << strprintf("  %-22s %s\n", s.name.c_str(), s.summary.c_str());
    out << "strategies:\n";
    for (const StrategyEntry& e : strategyRegistry())
        out << strprintf("  %-22s %s [%s]\n", std::string(e.id).c_str(),
                         std::string(e.summary).c_str(), std::string(e.source).c_str());
    out << "strategy options:\n";
    for (const OptionSpec* spec : strategyOptionSpecs()) {
        std::string readers;
        for (const std::string_view id : strategiesReading(*spec))
            readers += (readers.empty() ? "" : ", ") + std::string(id);
        out << strprintf("  --%-20s default %s; read by %s\n", std::string(spec->name).c_str(),
                         std::string(spec->defaultValue).c_str(), readers.c_str());
    }
}

void printListJson(std::ostream& out) {
    using json = nlohmann::ordered_json;  // in the order of this function and the registry
    json scenes = json::array(), strategies = json::array(), options = json::array();
    for (const SceneListing& s : listScenes())
        scenes.push_back({{"name", s.name}, {"summary", s.summary}});
    const StrategyOptions defaults;
    for (const StrategyEntry& e : strategyRegistry()) {
        json names = json::array();
        for (const OptionSpec* spec : e.options) names.push_back(spec->name);
        strategies.push_back({{"id", e.id},
                              {"summary", e.summary},
                              {"source", e.source},
                              {"class", guaranteeName(guaranteeOf(e, defaults))},
                              {"ignores_alpha", e.ignoresAlpha},
                              {"options", names},
                              {"sized_by", e.sizedBy ? json(e.sizedBy->name) : json(nullptr)}});
    }
    static constexpr const char* kKinds[] = {"integer", "number", "choice", "flag"};
    for (const OptionSpec* spec : strategyOptionSpecs()) {
        json readers = json::array();
        for (const std::string_view id : strategiesReading(*spec)) readers.push_back(id);
        json o = {{"name", spec->name},
                  {"help", spec->help},
                  {"kind", kKinds[int(spec->kind)]},
                  {"default", spec->defaultValue},
                  {"read_by", readers}};
        if (spec->kind == OptionSpec::Kind::Integer || spec->kind == OptionSpec::Kind::Number) {
            o["min"] = spec->min;
            o["max"] = spec->max;
        }
        if (spec->kind == OptionSpec::Kind::Choice) {
            json words = json::array();
            for (const std::string_view c : spec->choices) words.push_back(c);
            o["choices"] = words;
        }
        options.push_back(std::move(o));
    }
    out << json{{"scenes", scenes}, {"strategies", strategies}, {"options", options}}.dump(2)
        << "\n";
}

}  // namespace oitref
