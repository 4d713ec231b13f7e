// Where the pipeline's parallel loops run: synchronously on the calling thread (threads = 0,
// the debugging path, as llvmpipe renders with zero threads), or in a oneTBB task_arena of a
// fixed number of threads. Work is always split into items whose results do not depend on
// which thread runs them, so every thread count gives the same bits.
#pragma once

#include "worker_scratch.h"

#include <cstddef>
#include <functional>
#include <memory>

namespace oitref {

class Executor {
public:
    // threads = 0: synchronous; threads >= 1: a task arena of that many threads.
    explicit Executor(int threads);
    ~Executor();
    Executor(const Executor&) = delete;
    Executor& operator=(const Executor&) = delete;

    int threads() const { return threads_; }
    // Calls body(i) for i in [0, count), in any order and concurrently unless synchronous.
    void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body) const;
    // Calls body(begin, end) for [0, chunk), [chunk, 2 chunk), ... up to count: the split
    // depends on count and chunk alone, never on the thread count.
    void parallelForChunks(std::size_t count, std::size_t chunk,
                           const std::function<void(std::size_t, std::size_t)>& body) const;

    // The tile scratch of this executor's workers, one slot each, and the calling worker's
    // (raster/worker_scratch.h): call scratchSlot() only from inside parallelFor's body.
    WorkerScratch& scratch() const { return scratch_; }
    ScratchSlot& scratchSlot() const;

    // The machine's hardware threads, the default thread count.
    static int hardwareThreads();

private:
    int threads_;
    struct Arena;  // wraps tbb::task_arena, kept out of this header
    std::unique_ptr<Arena> arena_;
    mutable WorkerScratch scratch_;
};

}  // namespace oitref
