// What this machine can do at most, measured, so that bench/profile_workloads.py can state each
// workload's time as a fraction of its floor (bench/RESULTS.md "Where the time goes"): the clock
// (a chain of dependent integer adds, one a cycle), the float throughput of one core (vectors of
// independent adds and multiplies, as the row kernels use them: no fused multiply-add), and the
// read and write bandwidth of one core and of all of them at buffer sizes from L1 to memory.
// Prints one JSON line.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The best of `repeats` timings of f(): the machine is shared, and a slow run says nothing of
// what it can do.
template <class F> double bestSeconds(int repeats, const F& f) {
    double best = 1e30;
    for (int r = 0; r < repeats; ++r) {
        const Clock::time_point t0 = Clock::now();
        f();
        best = std::min(best, secondsSince(t0));
    }
    return best;
}

// Cycles per second: 100 dependent adds per loop iteration, each one cycle of latency on every
// x86 core since the Pentium 4; the loop's own add and branch run beside them.
double clockHz() {
    constexpr std::uint64_t kIterations = 20'000'000;
    const double seconds = bestSeconds(5, [] {
        std::uint64_t x = 0;
        for (std::uint64_t i = 0; i < kIterations; ++i)
            asm volatile(".rept 100\n\tadd $1, %0\n\t.endr" : "+r"(x));
        asm volatile("" ::"r"(x));
    });
    return double(kIterations) * 100.0 / seconds;
}

// 8 floats: one AVX2 register, the build's vector width. A core whose AVX-512 runs as two 256-bit
// halves (this VM's Zen 4) has the same float throughput; one with full 512-bit pipes has twice.
using Vec = float __attribute__((vector_size(32)));
constexpr int kLanes = 8;

// Float operations per second of one core: 6 chains of adds and 6 of multiplies, independent of
// each other: enough to cover a latency of 3 cycles on 2 pipes of each, and few enough (14 live
// vectors) for the 16 vector registers, so that nothing spills.
double flopsPerSecond() {
    constexpr int kChains = 6;
    constexpr std::uint64_t kIterations = 5'000'000;
    double flops = 0;
    const double seconds = bestSeconds(5, [&] {
        Vec sums[kChains], products[kChains];
        for (int c = 0; c < kChains; ++c) {
            sums[c] = Vec{} + float(c);
            products[c] = Vec{} + 1.0f;
        }
        Vec step = Vec{} + 1e-7f, scale = Vec{} + 0.9999999f;
        asm volatile("" : "+x"(step), "+x"(scale));
        for (std::uint64_t i = 0; i < kIterations; ++i)
#pragma GCC unroll 6
            for (int c = 0; c < kChains; ++c) {
                sums[c] += step;
                products[c] *= scale;
            }
        for (int c = 0; c < kChains; ++c) asm volatile("" ::"x"(sums[c]), "x"(products[c]));
        flops = double(kIterations) * 2 * kChains * kLanes;
    });
    return flops / seconds;
}

// Bytes per second that `threads` threads read (sum) or write (fill) from buffers of `bytes`
// each, passing over them until about 1 GiB has moved per thread.
double bandwidth(std::size_t bytes, int threads, bool write) {
    const std::size_t n = bytes / sizeof(Vec);
    const std::size_t passes = std::max<std::size_t>(1, (std::size_t(1) << 30) / bytes);
    std::vector<std::vector<Vec>> buffers(std::size_t(threads), std::vector<Vec>(n, Vec{} + 1.0f));
    const auto work = [&](std::vector<Vec>& b) {
        if (write) {
            for (std::size_t p = 0; p < passes; ++p) {
                const Vec v = Vec{} + float(p);
                for (std::size_t i = 0; i < n; ++i) b[i] = v;
                asm volatile("" ::"r"(b.data()) : "memory");
            }
        } else {
            // 12 chains of adds: the loads, not the adds' latency, must be the limit (2-3 loads
            // of 32 bytes a cycle from L1 against 12 adds in flight over 3 cycles).
            constexpr std::size_t kChains = 12;
            Vec acc[kChains] = {};
            for (std::size_t p = 0; p < passes; ++p) {
                for (std::size_t i = 0; i + kChains <= n; i += kChains)
#pragma GCC unroll 12
                    for (std::size_t c = 0; c < kChains; ++c) acc[c] += b[i + c];
                asm volatile("" ::"r"(b.data()) : "memory");
            }
            Vec sum = {};
            for (const Vec& a : acc) sum += a;
            asm volatile("" ::"x"(sum));
        }
    };
    const double seconds = bestSeconds(3, [&] {
        std::vector<std::thread> pool;
        for (int t = 1; t < threads; ++t)
            pool.emplace_back(work, std::ref(buffers[std::size_t(t)]));
        work(buffers[0]);
        for (std::thread& t : pool) t.join();
    });
    return double(threads) * double(passes) * double(n * sizeof(Vec)) / seconds;
}

int run(int argc, char** argv) {
    CLI::App app{"What this machine can do at most: clock, float throughput, bandwidth"};
    int threads = int(std::max(1u, std::thread::hardware_concurrency()));
    app.add_option("--threads", threads, "threads of the all-cores bandwidth")
        ->check(CLI::Range(1, 1024));
    CLI11_PARSE(app, argc, argv);

    const double hz = clockHz(), flops = flopsPerSecond();
    std::printf("{\"clock_ghz\": %.3f, \"gflops_core\": %.2f, \"flops_per_cycle\": %.2f", hz * 1e-9,
                flops * 1e-9, flops / hz);
    for (const bool write : {false, true}) {
        std::printf(", \"%s_gbs\": {", write ? "write" : "read");
        const char* separator = "";
        for (const std::size_t kib : {16, 256, 4096, 262144}) {
            std::printf("%s\"%zu KiB\": [%.1f, %.1f]", separator, kib,
                        bandwidth(kib << 10, 1, write) * 1e-9,
                        bandwidth(kib << 10, threads, write) * 1e-9);
            separator = ", ";
        }
        std::printf("}");
    }
    std::printf(", \"threads\": %d}\n", threads);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    return run(argc, argv);
}
