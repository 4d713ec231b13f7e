// Maps what a subcommand throws to the exit status and the one line on stderr.
#include "exit_status.h"

#include "scenes/scene.h"

#include <new>

namespace oitref {

int runReportingErrors(const std::function<int()>& command, std::ostream& err) {
    try {
        return command();
    } catch (const InputError& e) {
        err << "oitref: error: " << e.what() << "\n";
        return 2;
    } catch (const SceneError& e) {
        err << "oitref: error: " << e.what() << "\n";
        return 2;
    } catch (const std::bad_alloc&) {
        // Sizes that cannot fit are refused up front as bad input (resolution, triangles,
        // A-buffer budget); running out anyway is a failure of this run on this machine (a
        // memory limit, other processes), not a fault of the input.
        err << "oitref: failed: out of memory: the scene, resolution or strategy buffers needed "
               "more memory than the process could get\n";
        return 1;
    } catch (const std::exception& e) {
        err << "oitref: failed: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace oitref
