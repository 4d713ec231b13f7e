// `oitref list`: the built-in and catalogue scenes, the strategies and their options, as text
// or (--json) as one JSON document for scripts (bench/tradeoff.py, bench/error_tables.py).
#pragma once

#include <iosfwd>

namespace oitref {

// Text: one line per scene, strategy and option.
void printList(std::ostream& out);

// JSON: {"scenes": [{"name", "summary"}], "strategies": [{"id", "summary", "source",
// "class" (with the default options), "ignores_alpha", "options", "sized_by"}], "options":
// [{"name", "help", "kind", "default", "read_by", then "min" and "max" for numbers or
// "choices" for words}]}.
void printListJson(std::ostream& out);

}  // namespace oitref
