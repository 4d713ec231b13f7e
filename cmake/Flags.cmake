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
