// The executor's loops: in order on the caller for 0 threads, else tbb::parallel_for in a
// task_arena of that many; fixed-size chunks; the hardware thread count (executor.h).
#include "executor.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace oitref {

struct Executor::Arena {
    explicit Arena(int threads) : arena(threads) {}
    tbb::task_arena arena;
};

Executor::Executor(int threads) : threads_(threads), scratch_(std::size_t(std::max(threads, 1))) {
    if (threads < 0) throw std::invalid_argument("thread count must be >= 0");
    if (threads > 0) arena_ = std::make_unique<Arena>(threads);
}

ScratchSlot& Executor::scratchSlot() const {
    // Inside the arena, each of its threads has a distinct index below its concurrency.
    const int index = arena_ ? tbb::this_task_arena::current_thread_index() : 0;
    if (index < 0 || index >= std::max(threads_, 1))
        throw std::logic_error("Executor::scratchSlot called outside the executor's loops");
    return scratch_.slot(std::size_t(index));
}

Executor::~Executor() = default;

void Executor::parallelForChunks(std::size_t count, std::size_t chunk,
                                 const std::function<void(std::size_t, std::size_t)>& body) const {
    parallelFor((count + chunk - 1) / chunk,
                [&](std::size_t c) { body(c * chunk, std::min(count, (c + 1) * chunk)); });
}

void Executor::parallelFor(std::size_t count, const std::function<void(std::size_t)>& body) const {
    if (!arena_) {
        for (std::size_t i = 0; i < count; ++i) body(i);
        return;
    }
    arena_->arena.execute([&] {
        // Grain 1: items are tiles or chunks, each already thousands of fragments of work.
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1),
                          [&](const tbb::blocked_range<std::size_t>& r) {
                              for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                          });
    });
}

int Executor::hardwareThreads() {
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(n);
}

}  // namespace oitref
