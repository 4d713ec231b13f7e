// Strict JSON parsing (json_parse.h).
#include "json_parse.h"

#include "scene.h"

#include <algorithm>
#include <set>
#include <vector>

namespace oitref {

namespace {

// "LINE:COLUMN" of byte `byte` of `text`, both from 1.
std::string lineColumn(std::string_view text, std::size_t byte) {
    byte = std::min(byte, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < byte; ++i) {
        column = text[i] == '\n' ? 1 : column + 1;
        line += text[i] == '\n';
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

// Refuses nesting deeper than kMaxJsonNesting, counting brackets outside strings.
void checkNesting(std::string_view text, const std::string& where) {
    int depth = 0;
    bool inString = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"') inString = true;
        if (c == '[' || c == '{') {
            if (++depth > kMaxJsonNesting)
                throw SceneError(where + ":" + lineColumn(text, i + 1) + ": nested deeper than " +
                                 std::to_string(kMaxJsonNesting) + " levels");
        }
        if (c == ']' || c == '}') --depth;
    }
}

}  // namespace

Json parseJson(std::string_view text, const std::string& where) {
    checkNesting(text, where);
    // The keys seen in each object being parsed, innermost last.
    std::vector<std::set<std::string>> keys;
    const Json::parser_callback_t strict = [&](int depth, nlohmann::detail::parse_event_t event,
                                               Json& parsed) {
        using Event = nlohmann::detail::parse_event_t;
        if (event == Event::object_start) keys.emplace_back();
        if (event == Event::object_end) keys.pop_back();
        if (event == Event::key && !keys.back().insert(parsed.get<std::string>()).second)
            throw SceneError(where + ": the key \"" + parsed.get<std::string>() +
                             "\" is given twice in one object (nesting level " +
                             std::to_string(depth) + "): a JSON object's keys must differ");
        return true;
    };
    try {
        return Json::parse(text.begin(), text.end(), strict);
    } catch (const Json::parse_error& e) {
        std::string what = e.what();
        const std::size_t bracket = what.find("] ");
        if (bracket != std::string::npos) what = what.substr(bracket + 2);
        throw SceneError(where + ":" + lineColumn(text, e.byte) + ": malformed JSON (byte " +
                         std::to_string(e.byte) + "): " + what);
    }
}

}  // namespace oitref
