// Checking, storing and reading strategy option values (strategy_options.h).
#include "strategy_options.h"

#include "registry.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace oitref {

namespace {

std::string lower(std::string_view text) {
    std::string s(text);
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// The whole of `text` as a finite number, or NaN.
double parseNumber(std::string_view text) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return NAN;
    return v;
}

std::string rangeText(const OptionSpec& spec) {
    const auto format = [&](double v) {
        char buffer[32];
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
        return std::string(buffer, ec == std::errc() ? end : buffer);
    };
    std::string text = "[";
    text += format(spec.min);
    text += ", ";
    text += format(spec.max);
    text += "]";
    return text;
}

}  // namespace

std::string checkOptionValue(const OptionSpec& spec, std::string_view text) {
    std::string expected;
    switch (spec.kind) {
    case OptionSpec::Kind::Integer: {
        const double v = parseNumber(text);
        if (v >= spec.min && v <= spec.max && v == std::floor(v)) return {};
        expected = "a whole number in " + rangeText(spec);
        break;
    }
    case OptionSpec::Kind::Number: {
        const double v = parseNumber(text);
        if (spec.openRange ? v > spec.min && v < spec.max : v >= spec.min && v <= spec.max)
            return {};
        expected = "a finite number in " + rangeText(spec);
        if (spec.openRange) expected.front() = '(', expected.back() = ')';
        break;
    }
    case OptionSpec::Kind::Choice: {
        const std::string word = lower(text);
        if (std::find(spec.choices.begin(), spec.choices.end(), word) != spec.choices.end())
            return {};
        expected = "one of";
        for (const std::string_view c : spec.choices) {
            expected += ' ';
            expected += c;
        }
        break;
    }
    case OptionSpec::Kind::Flag:
        if (text == "true" || text == "false") return {};
        expected = "true or false";
        break;
    }
    return "--" + std::string(spec.name) + ": expected " + expected + ", got '" +
           std::string(text) + "'";
}

StrategyOptions::StrategyOptions(
    std::initializer_list<std::pair<std::string_view, std::string_view>> values) {
    for (const auto& [name, text] : values) set(name, text);
}

void StrategyOptions::set(const OptionSpec& spec, std::string_view text) {
    if (const std::string error = checkOptionValue(spec, text); !error.empty())
        throw std::invalid_argument(error);
    const std::string value =
        spec.kind == OptionSpec::Kind::Choice ? lower(text) : std::string(text);
    for (auto& [s, v] : values_)
        if (s->name == spec.name) {
            v = value;
            return;
        }
    values_.emplace_back(&spec, value);
}

void StrategyOptions::set(std::string_view name, std::string_view text) {
    const OptionSpec* spec = findStrategyOption(name);
    if (!spec) throw std::invalid_argument("no strategy has an option --" + std::string(name));
    set(*spec, text);
}

std::string_view StrategyOptions::text(const OptionSpec& spec) const {
    for (const auto& [s, v] : values_)
        if (s->name == spec.name) return v;
    return spec.defaultValue;
}

long long StrategyOptions::integer(const OptionSpec& spec) const {
    return static_cast<long long>(number(spec));  // checked whole, in range: "1e3" is 1000
}

double StrategyOptions::number(const OptionSpec& spec) const {
    return parseNumber(text(spec));
}

std::string StrategyOptions::choice(const OptionSpec& spec) const {
    return lower(text(spec));
}

bool StrategyOptions::flag(const OptionSpec& spec) const {
    return text(spec) == "true";
}

std::string StrategyOptions::commandLine(std::span<const OptionSpec* const> of) const {
    std::string line;
    for (const auto& [spec, value] : values_) {
        const std::string_view name = spec->name;  // a structured binding cannot be captured
        const auto read = [name](const OptionSpec* o) { return o->name == name; };
        if (std::none_of(of.begin(), of.end(), read)) continue;
        if (spec->kind == OptionSpec::Kind::Flag && value == "false") continue;
        line += " --" + std::string(spec->name);
        if (spec->kind != OptionSpec::Kind::Flag) line += " " + value;
    }
    return line;
}

}  // namespace oitref
