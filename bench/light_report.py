#!/usr/bin/env python3
"""RESULTS.md's light-culling tables from bench/light_bench's JSON output (medians).

    build/bench/light_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \\
        --benchmark_out_format=json --benchmark_out=light.json
    bench/light_report.py light.json
"""
import sys

from abuffer_report import medians

CULLINGS = ["none", "raster", "analytic"]


def table(runs, first, family, rows, last="lights per cell (mean / max)"):
    """One table: `rows` are (first column, args of the benchmark, culling name)."""
    print(f"| {first} | culling | ms / frame | light culling ms | stage 2 ms | {last} |")
    print("| --- | --- | --- | --- | --- | --- |")
    for value, args, culling in rows:
        b = runs.get((family,) + args)
        if not b:
            continue
        cells = (f"{b['lights_per_cell']:.2f} / {b['lights_per_slice']:.2f}"
                 if family == "BM_LightSlices" else
                 f"{b['lights_per_cell']:.2f} / {b['max_lights_per_cell']:.0f}")
        print(f"| {value} | {culling} | {b['real_time']:.1f} | {b['light_culling_ms']:.2f} | "
              f"{b['stage2_ms']:.1f} | {cells} |")
    print()


def main():
    runs = medians(sys.argv[1])
    table(runs, "lights", "BM_LightCulling",
          [(n, (n, c), name) for n in (1, 4, 16, 64, 256, 1024)
           for c, name in enumerate(CULLINGS)])
    table(runs, "cell px", "BM_LightCellSize",
          [(cell, (cell, c), CULLINGS[c]) for cell in (8, 16, 32, 64) for c in (1, 2)])
    table(runs, "lights, depth slices", "BM_LightSlices",
          [(f"{n}, {s}", (n, s), "raster") for n in (256, 1024) for s in (0, 8, 16, 32)],
          last="lights per cell / per slice")


if __name__ == "__main__":
    main()
