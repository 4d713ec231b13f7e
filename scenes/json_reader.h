// Reading a JSON scene document with error messages that name the file and the key path
// (`objects[2].material.colour`). An object reader records every key it is asked for, so that
// finish() can reject the keys nobody asked for as unknown: a typo is an error, not a default.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace oitref {

// Ordered, so that materials and objects keep the order of the file.
using Json = nlohmann::ordered_json;

class JsonReader {
public:
    // `where` names the document in messages: a file path or a built-in scene name.
    JsonReader(const Json& value, std::string path, std::string where);

    const Json& json() const { return *value_; }
    const std::string& path() const { return path_; }
    const std::string& where() const { return where_; }

    // Throws SceneError "WHERE: PATH: problem".
    [[noreturn]] void fail(std::string_view problem) const;

    // Object members. at() requires the key, find() allows it to be absent; both record it.
    JsonReader at(std::string_view key);
    std::optional<JsonReader> find(std::string_view key);
    bool has(std::string_view key) const;
    // Rejects every member that was not asked for. Call after the last at()/find().
    void finish() const;
    // Every member of an object whose keys the document chooses (the materials by name), in
    // order, each known; in time linear in the members, where at() per key is quadratic (the
    // members of an ordered_json are searched in turn).
    std::vector<std::pair<std::string, JsonReader>> members();

    // Arrays.
    std::size_t size() const;
    JsonReader element(std::size_t i) const;

    bool isString() const { return value_->is_string(); }
    bool isNumber() const { return value_->is_number(); }
    bool isObject() const { return value_->is_object(); }
    bool isArray() const { return value_->is_array(); }

    void expectObject() const;
    float number() const;            // finite as a float
    float unitInterval() const;      // a number in [0, 1]
    float positive() const;          // a number > 0
    glm::vec3 vec3OrNumber() const;  // [x, y, z], or a number for the same value on each axis
    int integer(int min, int max) const;
    bool boolean() const;
    std::string string() const;
    template <int N> glm::vec<N, float> vec() const;
    std::vector<float> numbers() const;  // a flat array of numbers
    std::vector<std::uint32_t> indices() const;
    glm::mat4 matrix() const;  // 16 numbers, column-major

    // Optional members with defaults.
    float number(std::string_view key, float fallback);
    int integer(std::string_view key, int fallback, int min, int max);
    bool boolean(std::string_view key, bool fallback);
    std::string string(std::string_view key, std::string fallback);
    template <int N> glm::vec<N, float> vec(std::string_view key, glm::vec<N, float> fallback);
    float positive(std::string_view key, float fallback);
    glm::vec3 color(std::string_view key, glm::vec3 fallback);  // components >= 0

private:
    void expectArray() const;
    std::string typeName() const;

    const Json* value_;
    std::string path_;
    std::string where_;
    std::vector<std::string> known_;  // in the order asked, for the message of finish()
    bool allKnown_ = false;           // members() took every member
};

}  // namespace oitref
