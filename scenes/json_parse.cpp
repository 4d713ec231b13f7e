// Strict JSON parsing in linear time (json_parse.h): nlohmann's SAX parser, which is iterative,
// feeds a builder of our own that refuses repeated keys as it inserts them and counts the
// values against the memory budget. (nlohmann's parser with a callback, used before, took
// 2 s for 100,000 empty objects and four times as long for twice as many.)
#include "json_parse.h"

#include "input_file.h"
#include "memory_budget.h"
#include "scene_error.h"

#include <algorithm>
#include <memory>
#include <unordered_set>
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

// Refuses nesting deeper than kMaxJsonNesting, counting brackets outside strings, with the
// place it happens.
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

// Builds a document of type J from nlohmann's SAX events (the interface of
// nlohmann::json_sax). The containers being filled are on a stack; a value goes into the
// innermost, as an array element or as the value of the key just read.
template <class J> class DocumentBuilder {
public:
    using Object = typename J::object_t;

    DocumentBuilder(std::string_view text, const std::string& where, std::uint64_t maxValues)
        : text_(text), where_(where), maxValues_(maxValues) {}

    J take() { return std::move(root_); }

    bool null() { return add(J(nullptr)); }
    bool boolean(bool v) { return add(J(v)); }
    bool number_integer(typename J::number_integer_t v) { return add(J(v)); }
    bool number_unsigned(typename J::number_unsigned_t v) { return add(J(v)); }
    bool number_float(typename J::number_float_t v, const std::string&) { return add(J(v)); }
    bool string(std::string& v) { return add(J(std::move(v))); }
    bool binary(typename J::binary_t& v) { return add(J::binary(std::move(v))); }

    bool start_object(std::size_t) {
        J* object = place(J::object());
        stack_.push_back({object, {}, 0, nullptr, {}});
        return true;
    }
    bool key(std::string& k) {
        Frame& f = stack_.back();
        Object& o = f.container->template get_ref<Object&>();
        if (!insertKey(f, o, k))
            throw SceneError(where_ + ": " + pathOf(false) + (stack_.size() > 1 ? ": " : "") +
                             "the key \"" + k + "\" is given twice in one object (nesting level " +
                             std::to_string(stack_.size()) + "): a JSON object's keys must differ");
        f.key = k;
        return true;
    }
    bool end_object() {
        stack_.pop_back();
        return true;
    }
    bool start_array(std::size_t) {
        J* array = place(J::array());
        stack_.push_back({array, {}, 0, nullptr, {}});
        return true;
    }
    bool end_array() {
        stack_.pop_back();
        return true;
    }

    bool parse_error(std::size_t position, const std::string& token,
                     const nlohmann::detail::exception& e) {
        const std::string path = pathOf(true);
        if (e.id == 406)  // out_of_range: a number beyond double, `position` at its end
            throw SceneError(where_ + ":" +
                             lineColumn(text_, position + 1 - std::min(position, token.size())) +
                             ": " + (path.empty() ? "" : path + ": ") + "the number " + token +
                             " is beyond the range of a double");
        const std::string at = where_ + ":" + lineColumn(text_, position) + ": ";
        std::string what = e.what();
        const std::size_t bracket = what.find("] ");
        if (bracket != std::string::npos) what = what.substr(bracket + 2);
        throw SceneError(at + "malformed JSON (byte " + std::to_string(position) + "): " + what);
    }

private:
    struct Frame {
        J* container;
        std::string key;    // an object's last key
        std::size_t index;  // an array's next index
        J* pending;         // an object's value for `key`
        // An object's keys, once it has more than a few (plain documents' maps find their own).
        std::unique_ptr<std::unordered_set<std::string>> keys;
    };

    // Inserts `k` with a null value, pointing `f.pending` at it; false when it is there already.
    bool insertKey(Frame& f, Object& o, const std::string& k) {
        if constexpr (std::is_same_v<J, nlohmann::ordered_json>) {
            // ordered_map finds a key by walking its vector: a hash set from the ninth key on
            // keeps an object of many keys linear.
            constexpr std::size_t kLinear = 8;
            if (o.size() < kLinear) {
                for (const auto& [existing, value] : o)
                    if (existing == k) return false;
            } else {
                if (!f.keys) {
                    f.keys = std::make_unique<std::unordered_set<std::string>>();
                    for (const auto& [existing, value] : o) f.keys->insert(existing);
                }
                if (!f.keys->insert(k).second) return false;
            }
            auto& elements = static_cast<typename Object::Container&>(o);
            elements.emplace_back(k, J());
            f.pending = &elements.back().second;
            return true;
        } else {
            const auto [it, inserted] = o.emplace(k, J());
            f.pending = &it->second;
            return inserted;
        }
    }

    // Puts `v` where the next value goes; returns it there.
    J* place(J&& v) {
        if (++values_ > maxValues_)
            throw SceneError(where_ + ": more than " + std::to_string(maxValues_) +
                             " values: as a document they would take more than the memory this "
                             "run may use (about " +
                             std::to_string(kJsonValueBytes) + " bytes each)");
        if (stack_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& f = stack_.back();
        if (f.container->is_array()) {
            ++f.index;
            auto& a = f.container->template get_ref<typename J::array_t&>();
            a.push_back(std::move(v));
            return &a.back();
        }
        *f.pending = std::move(v);
        return f.pending;
    }
    bool add(J&& v) {
        place(std::move(v));
        return true;
    }

    // "objects[2].mesh.file": where the parser is now. Each open container but the innermost
    // is the last value of its parent; in the innermost, `next` names the value being read (an
    // array's next element, an object's value of its last key), else only the container.
    std::string pathOf(bool next) const {
        std::string path;
        for (std::size_t i = 0; i < stack_.size(); ++i) {
            const Frame& f = stack_[i];
            const bool innermost = i + 1 == stack_.size();
            if (innermost && !next) break;
            if (f.container->is_array()) {
                path += '[';
                path += std::to_string(innermost ? f.index : f.index - 1);
                path += ']';
            } else if (!f.key.empty()) {
                if (!path.empty()) path += '.';
                path += f.key;
            }
        }
        return path;
    }

    std::string_view text_;
    const std::string& where_;
    std::uint64_t maxValues_;
    std::uint64_t values_ = 0;
    J root_;
    std::vector<Frame> stack_;
};

template <class J> J parseAs(std::string_view text, const std::string& where) {
    checkNesting(text, where);
    DocumentBuilder<J> builder(text, where, memoryAvailable() / kJsonValueBytes);
    J::sax_parse(text.begin(), text.end(), &builder);
    return builder.take();
}

}  // namespace

Json parseJson(std::string_view text, const std::string& where) {
    return parseAs<Json>(text, where);
}

nlohmann::json parsePlainJson(std::string_view text, const std::string& where) {
    return parseAs<nlohmann::json>(text, where);
}

nlohmann::json readPlainJsonFile(const std::filesystem::path& file, std::string_view what) {
    return parsePlainJson(readInputFile(file, what), file.string());
}

}  // namespace oitref
