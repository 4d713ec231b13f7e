// Mutates scene files, mesh files and scene specs for the fuzz tests.
#include "mutator.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cctype>
#include <vector>

namespace oitref::test {

namespace {

using Json = nlohmann::ordered_json;

// Values at which number handling breaks: signs, zero, denormals, the ends of float, int32,
// uint32 and int64, the resolution and count limits, and what overflows each.
constexpr std::array<const char*, 44> kNumbers = {
    "0",          "-0.0",       "1",          "-1",         "0.5",         "2",
    "3",          "7",          "16",         "255",        "256",         "1023",
    "1024",       "4096",       "16384",      "16385",      "65536",       "1000000",
    "10000000",   "1000000000", "2147483647", "2147483648", "-2147483648", "-2147483649",
    "4294967296", "1e19",       "-1e19",      "1e-7",       "1e-30",       "1e-45",
    "1e-320",     "3.4e38",     "3.5e38",     "1e39",       "-1e39",       "1e300",
    "-1e300",     "1.7e308",    "0.9999999",  "1.0000001",  "179.99999",   "180",
    "1e-10",      "-3.4e38"};

// Other values a key may be given instead of the one it expects.
const std::array<Json, 14> kValues = {Json(nullptr),
                                      Json(true),
                                      Json(false),
                                      Json(""),
                                      Json("x"),
                                      Json("$alpha"),
                                      Json("$missing"),
                                      Json("meshes/bunny.ply"),
                                      Json("/dev/zero"),
                                      Json::array(),
                                      Json::object(),
                                      Json::array({1, 2, 3}),
                                      Json::array({0, 0, 0}),
                                      Json(std::string(300, 'a'))};

// Every node of the document, by pointer, in document order.
void collect(const Json& node, const Json::json_pointer& at, std::vector<Json::json_pointer>& out) {
    out.push_back(at);
    if (node.is_object())
        for (const auto& [key, value] : node.items()) collect(value, at / key, out);
    else if (node.is_array())
        for (std::size_t i = 0; i < node.size(); ++i) collect(node[i], at / i, out);
}

// Whether `inner` is `outer` or lies under it.
bool within(const Json::json_pointer& inner, const Json::json_pointer& outer) {
    const std::string a = inner.to_string(), b = outer.to_string();
    return a == b || a.starts_with(b + "/");
}

}  // namespace

std::string Mutator::interestingNumber() {
    return kNumbers[pick(kNumbers.size())];
}

std::string Mutator::mutateJson(const std::string& text) {
    Json doc = Json::parse(text, nullptr, false);
    if (doc.is_discarded()) return mutateBytes(text);
    const int changes = 1 + int(pick(4));
    for (int c = 0; c < changes; ++c) {
        std::vector<Json::json_pointer> nodes;
        collect(doc, Json::json_pointer(), nodes);
        const Json::json_pointer at = nodes[pick(nodes.size())];
        Json& node = doc[at];
        const bool root = at.empty();
        switch (pick(9)) {
        case 0:  // a number where a number was, or anywhere
        case 1: node = Json::parse(interestingNumber()); break;
        case 2:
            if (!root) node = kValues[pick(kValues.size())];
            break;
        case 3:  // remove the node from its parent
            if (!root) {
                Json& parent = doc[at.parent_pointer()];
                if (parent.is_object())
                    parent.erase(at.back());
                else
                    parent.erase(std::size_t(std::stoul(at.back())));
            }
            break;
        case 4:  // grow an array by a copy of one of its elements
            if (node.is_array() && !node.empty()) {
                const int copies = pick(8) == 0 ? 200 : 1;
                const Json element = node[pick(node.size())];
                for (int k = 0; k < copies; ++k) node.push_back(element);
            }
            break;
        case 5:  // a key from elsewhere in the document, moved into this object
            if (node.is_object()) {
                const Json::json_pointer from = nodes[pick(nodes.size())];
                if (!from.empty()) {
                    const Json value = doc[from];
                    doc[at][from.back()] = value;
                }
            }
            break;
        case 6:  // swap with another node
        {
            const Json::json_pointer other = nodes[pick(nodes.size())];
            if (!root && !other.empty() && !within(at, other) && !within(other, at)) {
                Json a = doc[at];
                doc[at] = doc[other];
                doc[other] = std::move(a);
            }
            break;
        }
        case 7:  // nested in arrays, on either side of the loader's nesting limit (100)
            for (int depth = 1 + int(pick(150)); depth > 0; --depth) node = Json::array({node});
            break;
        default:  // scale or negate a number
            if (node.is_number()) {
                const double factors[] = {-1.0, 1e3, 1e6, 1e-6, 1e30};
                node = node.get<double>() * factors[pick(5)];
            }
        }
    }
    std::string out = doc.dump(pick(2) == 0 ? -1 : 2);
    if (pick(8) == 0) {  // a key given twice, which a JSON library keeps silently
        const std::size_t brace = out.find('{', pick(out.size()));
        if (brace != std::string::npos) {
            const std::size_t colon = out.find(':', brace);
            const std::size_t quote = out.find('"', brace);
            if (colon != std::string::npos && quote != std::string::npos && quote < colon)
                out.insert(brace + 1, out.substr(quote, colon - quote + 1) + "0,");
        }
    }
    return pick(5) == 0 ? mutateBytes(out) : out;
}

std::string Mutator::mutateBytes(std::string data) {
    const int changes = 1 + int(pick(4));
    for (int c = 0; c < changes; ++c) {
        if (data.empty()) {
            data = interestingNumber();
            continue;
        }
        const std::size_t at = pick(data.size());
        switch (pick(7)) {
        case 0: data[at] = char(data[at] ^ (1 << pick(8))); break;
        case 1: {
            const char bytes[] = {'\0', '\xff', '\x7f', '\x80'};
            data[at] = bytes[pick(4)];
            break;
        }
        case 2: {  // the decimal number at or after `at`, replaced
            std::size_t start = at;
            while (start < data.size() && !std::isdigit(static_cast<unsigned char>(data[start])))
                ++start;
            std::size_t end = start;
            while (end < data.size() && (std::isdigit(static_cast<unsigned char>(data[end])) ||
                                         data[end] == '.' || data[end] == 'e' || data[end] == '-'))
                ++end;
            if (start < data.size()) data.replace(start, end - start, interestingNumber());
            break;
        }
        case 3: data.erase(at, 1 + pick(std::min<std::size_t>(64, data.size() - at))); break;
        case 4: {
            const std::size_t length = 1 + pick(std::min<std::size_t>(256, data.size() - at));
            data.insert(pick(data.size()), data.substr(at, length));
            break;
        }
        case 5: data.resize(at); break;
        default: {
            const char syntax[] = "{}[],:\"0123456789e-.";
            data.insert(at, 1 + pick(4), syntax[pick(sizeof syntax - 1)]);
        }
        }
    }
    return data;
}

std::string Mutator::mutateSpec(const std::string& spec) {
    const std::size_t colon = spec.find(':');
    const std::string name = spec.substr(0, colon);
    std::vector<std::string> pairs;
    if (colon != std::string::npos) {
        const std::string rest = spec.substr(colon + 1);
        std::size_t start = 0;
        // Values may be arrays ([0,0,0.3]): split at commas outside brackets.
        int depth = 0;
        for (std::size_t i = 0; i <= rest.size(); ++i) {
            if (i == rest.size() || (rest[i] == ',' && depth == 0)) {
                pairs.push_back(rest.substr(start, i - start));
                start = i + 1;
            } else if (rest[i] == '[') {
                ++depth;
            } else if (rest[i] == ']') {
                --depth;
            }
        }
    }
    const int changes = 1 + int(pick(3));
    for (int c = 0; c < changes && !pairs.empty(); ++c) {
        std::string& pair = pairs[pick(pairs.size())];
        const std::string key = pair.substr(0, pair.find('='));
        switch (pick(5)) {
        case 0:
        case 1: pair = key + "=" + interestingNumber(); break;
        case 2: {
            const char* values[] = {"",      "x",     "[1,2,3]", "[1e39,0,0]", "[0,0,0]",
                                    "nan",   "inf",   "-inf",    "true",       "b2f",
                                    "[[1]]", "1e400", "0x10",    "1,",         "="};
            pair = key + "=" + values[pick(15)];
            break;
        }
        case 3: pairs.push_back(pair); break;  // given twice
        default: pair = key;                   // no value
        }
    }
    std::string out = name;
    for (std::size_t i = 0; i < pairs.size(); ++i) out += (i == 0 ? ":" : ",") + pairs[i];
    return pick(6) == 0 ? mutateBytes(out) : out;
}

}  // namespace oitref::test
