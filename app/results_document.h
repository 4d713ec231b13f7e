// Reading back the results documents that `oitref validate --json` writes (validate_results.h,
// docs/results-schema.md), for `oitref report` and `oitref sweep merge`: the schema and its
// version checked, and what a reader relies on beyond the keys it reads.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

namespace oitref {

// Reads a results document; throws InputError naming the file when it is not JSON or not a
// results document of the schema version this build writes.
nlohmann::json readResults(const std::filesystem::path& file);

// What the report's page relies on beyond the keys it reads: the lists as long as the frames,
// sizes and counts in range, file maps of names. Throws std::invalid_argument saying what is
// wrong, which runReport reports with the file's name.
void checkShape(const nlohmann::json& doc);

}  // namespace oitref
