// The command's exit status and its one line on stderr, decided in one place for every
// subcommand (README "Exit status", docs/reliability.md): 0 success, 2 bad input, 3 images
// beyond the tolerance or a broken guarantee, 1 any other failure, out of memory included.
#pragma once

#include <functional>
#include <ostream>
#include <stdexcept>

namespace oitref {

// Bad input found before any output is written: exit status 2. Thrown by every command and by
// the readers of the files it is given; the scene loader's SceneError is its sibling.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Runs `command` and returns its exit status; an exception it throws becomes 2 (InputError,
// SceneError) or 1 (anything else), with one line on `err` saying what went wrong.
int runReportingErrors(const std::function<int()>& command, std::ostream& err);

}  // namespace oitref
