// The strategies' options as the registry declares them: every value a user can type is
// checked against its spec (NaN, infinities, extremes, wrong words), defaults read back, and a
// strategy's guarantee follows its options.
#include "oit/registry.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace oitref {
namespace {

TEST(StrategyOptions, EveryOptionIsDeclaredOnceWithHelpAndAReader) {
    std::set<std::string_view> names;
    ASSERT_FALSE(strategyOptionSpecs().empty());
    for (const OptionSpec* spec : strategyOptionSpecs()) {
        EXPECT_TRUE(names.insert(spec->name).second) << spec->name << " declared twice";
        EXPECT_FALSE(spec->help.empty()) << spec->name;
        EXPECT_FALSE(strategiesReading(*spec).empty()) << spec->name;
        EXPECT_EQ(findStrategyOption(spec->name), spec);
        if (spec->kind == OptionSpec::Kind::Choice) {
            EXPECT_FALSE(spec->choices.empty()) << spec->name;
        }
    }
    // Two rows naming options of the same name must name the same spec.
    for (const StrategyEntry& e : strategyRegistry())
        for (const OptionSpec* spec : e.options) EXPECT_EQ(findStrategyOption(spec->name), spec);
}

TEST(StrategyOptions, DefaultsReadBackAndEveryStrategyBuildsWithThem) {
    const StrategyOptions none;
    for (const OptionSpec* spec : strategyOptionSpecs()) {
        EXPECT_TRUE(checkOptionValue(*spec, spec->defaultValue).empty()) << spec->name;
        if (spec->kind == OptionSpec::Kind::Flag) {
            EXPECT_FALSE(none.flag(*spec)) << spec->name;
        }
    }
    for (const StrategyEntry& e : strategyRegistry()) EXPECT_NE(e.create(none), nullptr) << e.id;
}

// The shortest text that reads back as v.
std::string text(double v) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, end);
}

// What the fuzzers feed every option: each refused with a message naming the option.
TEST(StrategyOptions, HostileValuesAreRefusedNamingTheOption) {
    const char* const hostile[] = {"nan",   "NaN",    "-nan",  "inf",  "-inf",   "infinity",
                                   "1e400", "-1e400", "",      " 1",   "1 ",     "0x10",
                                   "1,5",   "--",     "true!", "\xff", "1e-400x"};
    for (const OptionSpec* spec : strategyOptionSpecs()) {
        for (const char* text : hostile) {
            const std::string error = checkOptionValue(*spec, text);
            EXPECT_FALSE(error.empty()) << spec->name << " accepted '" << text << "'";
            EXPECT_NE(error.find("--" + std::string(spec->name)), std::string::npos) << error;
        }
        StrategyOptions o;
        EXPECT_THROW(o.set(*spec, "nan"), std::invalid_argument) << spec->name;
        if (spec->kind == OptionSpec::Kind::Integer || spec->kind == OptionSpec::Kind::Number) {
            const double below = std::nextafter(spec->min, -INFINITY);
            const double above = std::nextafter(spec->max, INFINITY);
            for (const double v : {below, above, -1e308, 1e308})
                EXPECT_FALSE(checkOptionValue(*spec, text(v)).empty())
                    << spec->name << " accepted " << v;
            if (!spec->openRange) {
                EXPECT_TRUE(checkOptionValue(*spec, text(spec->min)).empty());
                EXPECT_TRUE(checkOptionValue(*spec, text(spec->max)).empty());
            }
        }
        if (spec->kind == OptionSpec::Kind::Integer) {
            EXPECT_FALSE(checkOptionValue(*spec, "0.5").empty()) << spec->name;
        }
    }
}

TEST(StrategyOptions, ValuesReadAsTyped) {
    StrategyOptions o{{"peel-layers", "1e3"}, {"wboit-weight", "EQ10"}, {"abuffer-grow", "true"}};
    EXPECT_EQ(o.integer(*findStrategyOption("peel-layers")), 1000);
    EXPECT_EQ(o.choice(*findStrategyOption("wboit-weight")), "eq10");
    EXPECT_TRUE(o.flag(*findStrategyOption("abuffer-grow")));
    o.set("peel-layers", "4");  // a second set replaces the first
    EXPECT_EQ(o.integer(*findStrategyOption("peel-layers")), 4);
    EXPECT_EQ(o.commandLine(findStrategy("peel")->options), " --peel-layers 4");
    EXPECT_EQ(o.commandLine(findStrategy("presort-lf")->options), " --abuffer-grow");
    EXPECT_EQ(o.commandLine(findStrategy("opaque")->options), "");
    EXPECT_THROW(o.set("no-such-option", "1"), std::invalid_argument);
}

TEST(StrategyOptions, GuaranteesFollowTheOptions) {
    EXPECT_EQ(guaranteeOf(*findStrategy("peel"), {}).kind, ToleranceClass::Exact);
    EXPECT_EQ(guaranteeOf(*findStrategy("peel"), {{"peel-layers", "3"}}).kind,
              ToleranceClass::Approximate);
    EXPECT_EQ(guaranteeOf(*findStrategy("dual-peel"), {{"peel-layers", "3"}}).kind,
              ToleranceClass::Approximate);
    const Guarantee post = guaranteeOf(*findStrategy("ppll-postsort"), {});
    EXPECT_EQ(post.kind, ToleranceClass::ExactWithinLayers);
    EXPECT_EQ(post.layers, 64);
    const Guarantee star = guaranteeOf(*findStrategy("presort-cs*"), {{"saturation", "0.75"}});
    EXPECT_EQ(star.kind, ToleranceClass::Bounded);
    EXPECT_EQ(star.saturation, 0.75);
    // An option a strategy does not read leaves its guarantee alone.
    EXPECT_EQ(guaranteeOf(*findStrategy("presort-lf"), {{"peel-layers", "3"}}).kind,
              ToleranceClass::Exact);
}

}  // namespace
}  // namespace oitref
