// The memory a run may use, which bounds the sizes a scene may ask for (docs/security.md
// "Within the memory budget"): the least of physical memory, the process limits (ulimit -v, -d),
// the memory cgroup's limit (a container, a cluster job) and $OITREF_MEMORY_MB.
#pragma once

#include <cstdint>

namespace oitref {

// In bytes. Throws SceneError when $OITREF_MEMORY_MB is set but is not a positive integer.
std::uint64_t memoryAvailable();

}  // namespace oitref
