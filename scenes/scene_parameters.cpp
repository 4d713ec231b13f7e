// Splitting NAME:key=value specs, typing each override by its default, and "$key" substitution in
// scene documents (scene_parameters.h).
#include "scene_parameters.h"

#include "json_parse.h"
#include "scene.h"

#include <charconv>
#include <cmath>
#include <string_view>
#include <unordered_map>

namespace oitref {

namespace {

// The first comma of `s` outside brackets, so that `eye=[0,0,3]` stays one item.
std::size_t topLevelComma(std::string_view s) {
    int depth = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '[' || s[i] == '{') ++depth;
        if (s[i] == ']' || s[i] == '}') --depth;
        if (s[i] == ',' && depth == 0) return i;
    }
    return std::string_view::npos;
}

}  // namespace

std::pair<std::string, ParameterOverrides> splitSceneSpec(std::string_view spec) {
    const std::size_t colon = spec.find(':');
    std::pair<std::string, ParameterOverrides> out{std::string(spec.substr(0, colon)), {}};
    if (colon == std::string_view::npos) return out;
    std::string_view rest = spec.substr(colon + 1);
    while (!rest.empty()) {
        const std::size_t comma = topLevelComma(rest);
        const std::string_view item = rest.substr(0, comma);
        const std::size_t eq = item.find('=');
        if (eq == std::string_view::npos || eq == 0)
            throw SceneError(out.first + ": parameter '" + std::string(item) +
                             "' is not of the form key=value");
        const std::string key(item.substr(0, eq));
        for (const auto& [k, v] : out.second)
            if (k == key) throw SceneError(out.first + ": parameter '" + key + "' is given twice");
        out.second.emplace_back(key, std::string(item.substr(eq + 1)));
        if (comma == std::string_view::npos) break;
        rest = rest.substr(comma + 1);
        if (rest.empty())
            throw SceneError(out.first + ": a parameter is missing after the last ','");
    }
    return out;
}

namespace {

Json convertOverride(const Json& fallback, const std::string& text, const std::string& context) {
    if (fallback.is_number()) {
        double d = 0.0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), d);
        if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(d))
            throw SceneError(context + ": expected a finite number, got '" + text + "'");
        // 2^53: beyond it a double no longer holds every integer, and the cast below would
        // be undefined for out-of-range values.
        if (fallback.is_number_integer() && std::abs(d) < 9007199254740992.0 && d == std::trunc(d))
            return std::int64_t(d);
        return d;
    }
    if (fallback.is_boolean()) {
        if (text == "true" || text == "1") return true;
        if (text == "false" || text == "0") return false;
        throw SceneError(context + ": expected true or false, got '" + text + "'");
    }
    if (fallback.is_string()) return text;
    const Json parsed = parseJson(text, context);
    if (parsed.type() != fallback.type())
        throw SceneError(context + ": expected JSON of the default's type (" +
                         std::string(fallback.type_name()) + "), got '" + text + "'");
    return parsed;
}

}  // namespace

Json resolveParameters(const Json& defaults, const ParameterOverrides& overrides,
                       std::string_view where) {
    Json values = defaults.is_null() ? Json::object() : defaults;
    for (const auto& [key, text] : overrides) {
        const std::string context = std::string(where) + ": parameter '" + key + "'";
        if (!values.contains(key)) {
            std::string known;
            for (const auto& [k, v] : values.items()) known += (known.empty() ? "" : ", ") + k;
            throw SceneError(
                context + ": unknown parameter (known: " + (known.empty() ? "none" : known) + ")");
        }
        values[key] = convertOverride(defaults[key], text, context);
    }
    return values;
}

namespace {

// The parameters by name: a lookup in an ordered_json searches its members in turn, and a scene
// of many parameters and references would be quadratic.
using ParameterIndex = std::unordered_map<std::string_view, const Json*>;

void substitute(Json& node, const ParameterIndex& values, const std::string& path,
                std::string_view where) {
    if (node.is_string()) {
        const std::string& s = node.get_ref<const std::string&>();
        if (s.size() < 2 || s[0] != '$') return;
        const auto it = values.find(std::string_view(s).substr(1));
        if (it == values.end())
            throw SceneError(std::string(where) + ": " + path + ": unknown parameter '" + s + "'");
        node = *it->second;
    } else if (node.is_array()) {
        for (std::size_t i = 0; i < node.size(); ++i)
            substitute(node[i], values, path + "[" + std::to_string(i) + "]", where);
    } else if (node.is_object()) {
        for (auto& [key, value] : node.items())
            substitute(value, values, path.empty() ? key : path + "." + key, where);
    }
}

}  // namespace

void substituteParameters(Json& document, const Json& values, std::string_view where) {
    ParameterIndex index;
    if (values.is_object())
        for (const auto& [key, value] : values.items()) index.emplace(key, &value);
    substitute(document, index, "", where);
}

}  // namespace oitref
