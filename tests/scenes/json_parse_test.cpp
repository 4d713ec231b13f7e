// The strict JSON parser (scenes/json_parse.h) against nlohmann's own document parser on random
// documents (both kinds of document: ordered and plain), and its refusals: a key given twice in
// an object of any size, at any depth; numbers beyond double, with their key path; nesting;
// malformed text by line and column; more values than the memory budget holds.
#include "scenes/json_parse.h"
#include "scenes/scene_error.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>

namespace oitref {
namespace {

std::string refusal(const std::string& text) {
    try {
        parseJson(text, "t.json");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "accepted";
}

// A random document: objects of up to 20 distinct keys, arrays, numbers of every kind,
// strings with escapes, to a depth of 6.
std::string randomJson(std::mt19937& rng, int depth) {
    const int kind = int(rng() % (depth >= 6 ? 5 : 7));
    switch (kind) {
    case 0: return "null";
    case 1: return rng() % 2 ? "true" : "false";
    case 2: return std::to_string(int(rng() % 2000) - 1000);
    case 3:
        return std::to_string(double(rng() % 100000) / 7.0) + "e" +
               std::to_string(int(rng() % 40) - 20);
    case 4: return "\"s" + std::to_string(rng() % 100) + "\\n\\u00e9\\\"\"";
    case 5: {
        std::string a = "[";
        for (int n = int(rng() % 6), i = 0; i < n; ++i) {
            if (i > 0) a += ',';
            a += randomJson(rng, depth + 1);
        }
        return a + "]";
    }
    default: {
        std::string o = "{";
        const int n = int(rng() % 20);
        for (int i = 0; i < n; ++i)
            o += (i ? ",\"k" : "\"k") + std::to_string(i * 7 % 23) + std::to_string(i) +
                 "\":" + randomJson(rng, depth + 1);
        return o + "}";
    }
    }
}

TEST(JsonParse, AgreesWithNlohmannsDocumentParser) {
    std::mt19937 rng(0x15a0);
    for (int i = 0; i < 2000; ++i) {
        const std::string text = randomJson(rng, 0);
        ASSERT_EQ(parseJson(text, "t.json").dump(), Json::parse(text).dump()) << text;
        ASSERT_EQ(parsePlainJson(text, "t.json").dump(), nlohmann::json::parse(text).dump())
            << text;
    }
}

// The ordered document finds a repeated key by a walk up to 8 keys and by a hash beyond:
// both ways, at the first and the last place, nested.
TEST(JsonParse, AKeyGivenTwiceIsRefusedInObjectsOfAnySize) {
    for (const int keys : {2, 8, 9, 30, 5000}) {
        for (const int repeat : {0, keys - 1}) {
            std::string object = "{";
            for (int i = 0; i < keys; ++i)
                object += "\"k" + std::to_string(i) + "\": " + std::to_string(i) + ",";
            object += "\"k" + std::to_string(repeat) + "\": 0}";
            const std::string text = "{\"a\": [1, " + object + "]}";
            const std::string m = refusal(text);
            EXPECT_NE(
                m.find("t.json: a[1]: the key \"k" + std::to_string(repeat) + "\" is given twice"),
                std::string::npos)
                << keys << " keys: " << m.substr(0, 200);
            try {
                parsePlainJson(text, "t.json");
                ADD_FAILURE() << "the plain document took a key twice";
            } catch (const SceneError& e) {
                EXPECT_NE(std::string(e.what()).find("is given twice"), std::string::npos);
            }
        }
    }
    EXPECT_EQ(refusal("{\"a\": 1, \"a\": 2}").rfind("t.json: the key \"a\" is given twice", 0), 0u);
}

TEST(JsonParse, NumbersBeyondDoubleAreRefusedWithTheirPath) {
    for (const auto& [text, where] : std::vector<std::pair<std::string, std::string>>{
             {"[1, [2, 1e400]]", "t.json:1:9: [1][1]: the number 1e400"},
             {"{\"a\": {\"b\": [0, 0, -1e999]}}", "a.b[2]: the number -1e999"},
             {"{\"objects\": [{\"mesh\": {\"size\": 2e308}}]}",
              "objects[0].mesh.size: the number 2e308"},
             {"1e400", "t.json:1:1: the number 1e400"}}) {
        const std::string m = refusal(text);
        EXPECT_NE(m.find(where), std::string::npos) << m;
        EXPECT_NE(m.find("beyond the range of a double"), std::string::npos) << m;
    }
    EXPECT_EQ(parseJson("[1.7976931348623157e308, 4.9e-324, 18446744073709551615]", "t").dump(),
              Json::parse("[1.7976931348623157e308, 4.9e-324, 18446744073709551615]").dump());
}

TEST(JsonParse, NestingAndMalformedTextAreRefusedWhereTheyAre) {
    EXPECT_NE(refusal(std::string(101, '[') + std::string(101, ']'))
                  .find("t.json:1:101: nested deeper than 100 levels"),
              std::string::npos);
    EXPECT_EQ(refusal(std::string(100, '[') + std::string(100, ']')), "accepted");
    EXPECT_NE(refusal("{\n  \"a\": tru\n}").find("t.json:2:"), std::string::npos);
    EXPECT_NE(refusal("{\"a\": 1").find("malformed JSON"), std::string::npos);
}

TEST(JsonParse, MoreValuesThanTheBudgetHoldsAreRefusedByCount) {
    ::setenv("OITREF_MEMORY_MB", "1", 1);
    const std::size_t most = (std::size_t(1) << 20) / kJsonValueBytes;
    const auto list = [](std::size_t n) {  // n + 1 values: the list and its numbers
        std::string text = "[";
        for (std::size_t i = 0; i < n; ++i) text += i ? ",0" : "0";
        return text + "]";
    };
    EXPECT_NE(refusal(list(most)).find("more than " + std::to_string(most) + " values"),
              std::string::npos);
    EXPECT_EQ(parseJson(list(most - 1), "t").size(), most - 1);
    ::unsetenv("OITREF_MEMORY_MB");
}

}  // namespace
}  // namespace oitref
