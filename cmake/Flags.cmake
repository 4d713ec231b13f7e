# Warning and optimisation flags as INTERFACE targets, linked by every oitref target.

add_library(oitref_warnings INTERFACE)
target_compile_options(oitref_warnings INTERFACE
    -Wall -Wextra -Wpedantic  # the usual set; the tree builds clean with them
    -Wshadow                  # shadowed locals hide bugs in the nested raster loops
    -Wconversion -Wno-sign-conversion  # catch silent narrowing of fixed-point values
    -Wnon-virtual-dtor        # strategies are deleted through their interface
)

add_library(oitref_opt INTERFACE)
target_compile_options(oitref_opt INTERFACE
    $<$<CONFIG:Release>:-O3>  # the fragment loops rely on inlining and vectorisation
    -fno-math-errno           # lets sqrt/floor inline; no code reads errno
    -ffp-contract=off         # no fused multiply-add: the same bits on every x86-64 build
    # No -ffast-math: results must be bit-identical and NaN checks must keep working.
)

# The instruction set the fragment loops are compiled for. The default, `auto`, takes x86-64-v3
# (AVX2; what llvmpipe's JIT uses on such a CPU) when the building machine runs it, and the
# compiler's baseline otherwise; `baseline` forces the latter, any other value is passed to
# -march. The images are the same bits at every level: -ffp-contract=off keeps FMA out, and
# vectorized IEEE arithmetic rounds as scalar does (bench/RESULTS.md "Instruction set").
set(OITREF_ARCH "auto" CACHE STRING "Target ISA: auto, baseline, or a -march value")
if(OITREF_ARCH STREQUAL "auto")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    check_cxx_source_runs([[
        int main() {
            return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                           __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("movbe")
                       ? 0 : 1;
        }]] OITREF_HOST_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    set(OITREF_MARCH "")
    if(OITREF_HOST_RUNS_X86_64_V3)
        set(OITREF_MARCH -march=x86-64-v3)
    endif()
elseif(OITREF_ARCH STREQUAL "baseline")
    set(OITREF_MARCH "")
else()
    set(OITREF_MARCH -march=${OITREF_ARCH})
endif()
target_compile_options(oitref_opt INTERFACE ${OITREF_MARCH})
