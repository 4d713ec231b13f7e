// JsonReader's typed, range-checked accessors, key-path error messages and unknown-key rejection
// (json_reader.h).
#include "json_reader.h"

#include "scene.h"

#include <cmath>
#include <limits>
#include <string_view>
#include <unordered_set>

namespace oitref {

JsonReader::JsonReader(const Json& value, std::string path, std::string where)
    : value_(&value), path_(std::move(path)), where_(std::move(where)) {}

void JsonReader::fail(std::string_view problem) const {
    throw SceneError(where_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " +
                     std::string(problem));
}

std::string JsonReader::typeName() const {
    if (value_->is_number()) return "a number";
    if (value_->is_string()) return "a string";
    if (value_->is_boolean()) return "a boolean";
    if (value_->is_array()) return "an array";
    if (value_->is_object()) return "an object";
    return "null";
}

void JsonReader::expectObject() const {
    if (!value_->is_object()) fail("expected an object, got " + typeName());
}

void JsonReader::expectArray() const {
    if (!value_->is_array()) fail("expected an array, got " + typeName());
}

bool JsonReader::has(std::string_view key) const {
    return value_->is_object() && value_->contains(key);
}

std::optional<JsonReader> JsonReader::find(std::string_view key) {
    expectObject();
    known_.emplace_back(key);
    const auto it = value_->find(key);
    if (it == value_->end()) return std::nullopt;
    return JsonReader(*it, path_.empty() ? std::string(key) : path_ + "." + std::string(key),
                      where_);
}

JsonReader JsonReader::at(std::string_view key) {
    std::optional<JsonReader> r = find(key);
    if (!r) fail("missing key '" + std::string(key) + "'");
    return *r;
}

std::vector<std::pair<std::string, JsonReader>> JsonReader::members() {
    expectObject();
    allKnown_ = true;
    std::vector<std::pair<std::string, JsonReader>> r;
    for (const auto& [key, value] : value_->items())
        r.emplace_back(key, JsonReader(value, path_.empty() ? key : path_ + "." + key, where_));
    return r;
}

void JsonReader::finish() const {
    expectObject();
    if (allKnown_) return;
    // A set for the lookups: an object of many unknown keys is refused in linear time.
    const std::unordered_set<std::string_view> known(known_.begin(), known_.end());
    for (const auto& [key, value] : value_->items()) {
        if (known.count(key)) continue;
        std::string expected;
        for (const std::string& k : known_) expected += (expected.empty() ? "" : ", ") + k;
        JsonReader(value, path_.empty() ? key : path_ + "." + key, where_)
            .fail("unknown key" +
                  (expected.empty() ? std::string() : " (expected " + expected + ")"));
    }
}

std::size_t JsonReader::size() const {
    expectArray();
    return value_->size();
}

JsonReader JsonReader::element(std::size_t i) const {
    expectArray();
    return JsonReader((*value_)[i], path_ + "[" + std::to_string(i) + "]", where_);
}

float JsonReader::number() const {
    if (!value_->is_number()) fail("expected a number, got " + typeName());
    const double d = value_->get<double>();
    if (!std::isfinite(float(d))) fail("number out of float range");
    return float(d);
}

float JsonReader::unitInterval() const {
    const float v = number();
    if (v < 0.0f || v > 1.0f) fail("expected a value in [0, 1], got " + value_->dump());
    return v;
}

float JsonReader::positive() const {
    const float v = number();
    if (!(v > 0.0f)) fail("expected a positive number, got " + value_->dump());
    return v;
}

glm::vec3 JsonReader::vec3OrNumber() const {
    return isNumber() ? glm::vec3(number()) : vec<3>();
}

int JsonReader::integer(int min, int max) const {
    if (!value_->is_number()) fail("expected an integer, got " + typeName());
    const double d = value_->get<double>();
    if (d != std::floor(d)) fail("expected an integer, got " + value_->dump());
    if (d < double(min) || d > double(max))
        fail(value_->dump() + " is outside [" + std::to_string(min) + ", " + std::to_string(max) +
             "]");
    return int(d);
}

bool JsonReader::boolean() const {
    if (!value_->is_boolean()) fail("expected true or false, got " + typeName());
    return value_->get<bool>();
}

std::string JsonReader::string() const {
    if (!value_->is_string()) fail("expected a string, got " + typeName());
    return value_->get<std::string>();
}

template <int N> glm::vec<N, float> JsonReader::vec() const {
    if (!value_->is_array() || value_->size() != std::size_t(N))
        fail("expected an array of " + std::to_string(N) + " numbers, got " +
             (value_->is_array() ? std::to_string(value_->size()) + " elements" : typeName()));
    glm::vec<N, float> v(0.0f);
    for (int i = 0; i < N; ++i) v[i] = element(std::size_t(i)).number();
    return v;
}

template glm::vec<2, float> JsonReader::vec<2>() const;
template glm::vec<3, float> JsonReader::vec<3>() const;
template glm::vec<4, float> JsonReader::vec<4>() const;

std::vector<float> JsonReader::numbers() const {
    expectArray();
    std::vector<float> out;
    out.reserve(value_->size());
    for (std::size_t i = 0; i < value_->size(); ++i) {
        const Json& e = (*value_)[i];
        // The fast path skips building a child reader per element of a large inline mesh.
        if (e.is_number() && std::isfinite(float(e.get<double>())))
            out.push_back(float(e.get<double>()));
        else
            out.push_back(element(i).number());
    }
    return out;
}

std::vector<std::uint32_t> JsonReader::indices() const {
    expectArray();
    std::vector<std::uint32_t> out;
    out.reserve(value_->size());
    for (std::size_t i = 0; i < value_->size(); ++i)
        out.push_back(std::uint32_t(element(i).integer(0, std::numeric_limits<int>::max())));
    return out;
}

glm::mat4 JsonReader::matrix() const {
    const std::vector<float> m = numbers();
    if (m.size() != 16) fail("expected 16 numbers (column-major), got " + std::to_string(m.size()));
    glm::mat4 out(1.0f);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[c][r] = m[std::size_t(c * 4 + r)];
    return out;
}

float JsonReader::number(std::string_view key, float fallback) {
    const std::optional<JsonReader> r = find(key);
    return r ? r->number() : fallback;
}

float JsonReader::positive(std::string_view key, float fallback) {
    const std::optional<JsonReader> r = find(key);
    return r ? r->positive() : fallback;
}

glm::vec3 JsonReader::color(std::string_view key, glm::vec3 fallback) {
    const std::optional<JsonReader> r = find(key);
    if (!r) return fallback;
    const glm::vec3 c = r->vec<3>();
    if (glm::any(glm::lessThan(c, glm::vec3(0.0f)))) r->fail("colour components must be >= 0");
    return c;
}

int JsonReader::integer(std::string_view key, int fallback, int min, int max) {
    const std::optional<JsonReader> r = find(key);
    return r ? r->integer(min, max) : fallback;
}

bool JsonReader::boolean(std::string_view key, bool fallback) {
    const std::optional<JsonReader> r = find(key);
    return r ? r->boolean() : fallback;
}

std::string JsonReader::string(std::string_view key, std::string fallback) {
    const std::optional<JsonReader> r = find(key);
    return r ? r->string() : std::move(fallback);
}

template <int N>
glm::vec<N, float> JsonReader::vec(std::string_view key, glm::vec<N, float> fallback) {
    const std::optional<JsonReader> r = find(key);
    return r ? r->vec<N>() : fallback;
}

template glm::vec<2, float> JsonReader::vec<2>(std::string_view, glm::vec<2, float>);
template glm::vec<3, float> JsonReader::vec<3>(std::string_view, glm::vec<3, float>);
template glm::vec<4, float> JsonReader::vec<4>(std::string_view, glm::vec<4, float>);

}  // namespace oitref
