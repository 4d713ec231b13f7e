// Whether a reader refuses a bad input file: with the app's InputError, or with SceneError from
// the image reader it shares with the scene loader (scenes/image_file.h). Both are the same
// refusal to a user: one line and exit 2 (app/exit_status.h).
#pragma once

#include "app/exit_status.h"
#include "scenes/scene_error.h"

namespace oitref::test {

template <class F> bool refusesInput(F&& read) {
    try {
        read();
    } catch (const InputError&) {
        return true;
    } catch (const SceneError&) {
        return true;
    } catch (...) {
        return false;
    }
    return false;
}

}  // namespace oitref::test
