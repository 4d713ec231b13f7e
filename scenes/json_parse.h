// Parsing JSON text into a document, strictly and in linear time: malformed text and numbers
// beyond double are reported by line, column and key path; nesting deeper than kMaxJsonNesting
// is refused before the parser starts; a key given twice in one object is refused instead of
// silently losing one value; a document whose values would take more memory than the run may
// use is refused by its count (kJsonValueBytes each) before it is built.
#pragma once

#include "json_reader.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace oitref {

// Far beyond any scene file (the catalogue's deepest is 6 levels), far below what overflows an
// 8 MiB stack in the parameter substitution or in a recursive walk of the document.
inline constexpr int kMaxJsonNesting = 100;

// What one value of a parsed document takes, about (nlohmann's 16-byte value, its heap
// object or string, the allocator's overhead), for the memory check.
inline constexpr std::size_t kJsonValueBytes = 96;

// Throws SceneError "WHERE:LINE:COLUMN: ..." (or "WHERE: ...").
Json parseJson(std::string_view text, const std::string& where);

// The same into nlohmann's plain document (objects sorted by key), for results and manifests.
nlohmann::json parsePlainJson(std::string_view text, const std::string& where);

// The plain document of `file`, read under the rule of input_file.h; `what` names the file's
// role in messages ("results file").
nlohmann::json readPlainJsonFile(const std::filesystem::path& file, std::string_view what);

}  // namespace oitref
