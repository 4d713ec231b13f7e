// Parsing JSON text into a document, strictly: malformed text is reported by line and column,
// nesting deeper than kMaxJsonNesting is refused before the parser's recursion can overflow the
// stack, and a key given twice in one object is refused instead of silently losing one value.
#pragma once

#include "json_reader.h"

#include <string>
#include <string_view>

namespace oitref {

// Far beyond any scene file (the catalogue's deepest is 6 levels), far below what overflows an
// 8 MiB stack in the parser or the parameter substitution.
inline constexpr int kMaxJsonNesting = 100;

// Throws SceneError "WHERE:LINE:COLUMN: ..." (or "WHERE: ...").
Json parseJson(std::string_view text, const std::string& where);

}  // namespace oitref
