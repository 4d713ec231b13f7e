// Deterministic input mutation for the fuzz tests: JSON-aware changes to scene files (numbers
// set to the values that break code: zero, huge, tiny, the limits of float and of int; types
// swapped; keys removed, moved or given twice; arrays grown), byte-level changes to any text or
// binary file, and changes to built-in scene specs. A mutation depends only on the input and
// the generator's state, so a fixed seed gives the same sequence of inputs on every machine.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace oitref::test {

class Mutator {
public:
    explicit Mutator(std::uint64_t seed) : rng_(seed) {}

    // One to four structural changes to a JSON document, sometimes followed by byte-level
    // ones; text that is not JSON gets byte-level changes only.
    std::string mutateJson(const std::string& text);
    // One to four changes of bytes: bits flipped, bytes set to 0x00/0xff/0x7f/0x80, decimal
    // numbers replaced by interesting ones, spans deleted, duplicated or truncated.
    std::string mutateBytes(std::string data);
    // A built-in scene spec `NAME:key=value,...` with values replaced, keys dropped or doubled
    // and bytes changed.
    std::string mutateSpec(const std::string& spec);

    // A uniform index in [0, n).
    std::size_t pick(std::size_t n) {
        return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_);
    }

private:
    std::string interestingNumber();
    std::mt19937_64 rng_;
};

}  // namespace oitref::test
