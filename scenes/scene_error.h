// The error of bad input found while reading a scene or any other file a user gives oitref: the
// message names the file (or built-in scene) and the key or item. The command line maps it to
// exit status 2 (app/exit_status.h).
#pragma once

#include <stdexcept>

namespace oitref {

class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace oitref
