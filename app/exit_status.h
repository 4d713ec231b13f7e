// The command's exit status and its one line on stderr, decided in one place for every
// subcommand (README "Exit status", docs/reliability.md): 0 success, 2 bad input, 3 images
// beyond the tolerance or a broken guarantee, 1 any other failure, out of memory included.
#pragma once

#include <functional>
#include <ostream>

namespace oitref {

// Runs `command` and returns its exit status; an exception it throws becomes 2 (InputError,
// SceneError) or 1 (anything else), with one line on `err` saying what went wrong.
int runReportingErrors(const std::function<int()>& command, std::ostream& err);

}  // namespace oitref
