// The cost of parsing untrusted JSON (scenes/json_parse.h): documents of N empty objects in a
// list and one object of N keys, parsed by oitref's parser (nlohmann's SAX parser into a
// document built with a hash of keys per large object) and, in the same run, by nlohmann's
// parser with a callback that checks repeated keys, as oitref parsed before issue 31. Linear
// time shows as a constant time per value (s/value) across N.
#include "scenes/json_parse.h"

#include <benchmark/benchmark.h>

#include <set>
#include <string>
#include <vector>

namespace oitref {
namespace {

std::string emptyObjects(std::int64_t n) {
    std::string text = "{\"note\": [";
    for (std::int64_t i = 0; i < n; ++i) text += i ? ",{}" : "{}";
    return text + "]}";
}

std::string manyKeys(std::int64_t n) {
    std::string text = "{";
    for (std::int64_t i = 0; i < n; ++i)
        text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\": " + std::to_string(i);
    return text + "}";
}

// nlohmann's parser with the callback oitref used: the keys seen in each open object.
Json parseWithCallback(const std::string& text) {
    std::vector<std::set<std::string>> keys;
    const Json::parser_callback_t strict = [&](int, nlohmann::detail::parse_event_t event,
                                               Json& parsed) {
        using Event = nlohmann::detail::parse_event_t;
        if (event == Event::object_start) keys.emplace_back();
        if (event == Event::object_end) keys.pop_back();
        if (event == Event::key && !keys.back().insert(parsed.get<std::string>()).second)
            throw std::runtime_error("a key twice");
        return true;
    };
    return Json::parse(text.begin(), text.end(), strict);
}

template <class Parse> void run(benchmark::State& state, const std::string& text, Parse parse) {
    for (auto _ : state) {
        Json doc = parse(text);
        benchmark::DoNotOptimize(doc);
    }
    state.counters["s/value"] =
        benchmark::Counter(double(state.range(0)), benchmark::Counter::kIsIterationInvariantRate |
                                                       benchmark::Counter::kInvert);
}

void BM_EmptyObjectsSax(benchmark::State& state) {
    run(state, emptyObjects(state.range(0)),
        [](const std::string& t) { return parseJson(t, "bench.json"); });
}
void BM_EmptyObjectsCallback(benchmark::State& state) {
    run(state, emptyObjects(state.range(0)), parseWithCallback);
}
void BM_ManyKeysSax(benchmark::State& state) {
    run(state, manyKeys(state.range(0)),
        [](const std::string& t) { return parseJson(t, "bench.json"); });
}
void BM_ManyKeysCallback(benchmark::State& state) {
    run(state, manyKeys(state.range(0)), parseWithCallback);
}

BENCHMARK(BM_EmptyObjectsSax)
    ->Arg(100'000)
    ->Arg(200'000)
    ->Arg(400'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EmptyObjectsCallback)
    ->Arg(100'000)
    ->Arg(200'000)
    ->Arg(400'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ManyKeysSax)->Arg(10'000)->Arg(100'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ManyKeysCallback)->Arg(10'000)->Arg(30'000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace oitref

BENCHMARK_MAIN();
