#!/usr/bin/env python3
"""Turns classic_bench's JSON (run with --benchmark_repetitions=N
--benchmark_report_aggregates_only=true) into the markdown tables of bench/RESULTS.md
"Classic strategies": seed 002 Table 5.1, planes against llvmpipe, seed 001 Fig. 4.7 and 4.6.

    build/bench/classic_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \\
        --benchmark_min_time=0.1 --benchmark_out=classic.json --benchmark_out_format=json
    python3 bench/classic_report.py classic.json
"""
import json
import re
import sys

SEED002 = {  # Table 5.1, ms: wide, deep, deep-occluded (GPU of 2013, 100 frames)
    "opaque": (10.613, 10.226, 10.197), "additive": (10.597, 10.177, 10.178),
    "blend-unsorted": (10.597, 10.183, 10.181), "sorted-object-zwrite": (10.648, 10.232, 10.190),
    "multiplicative": (10.538, 10.139, 10.178)}
PEEL002 = [(10.776, 10.325, 10.352), (23.223, 22.057, 22.118), (35.655, 33.778, 33.881),
           (48.068, 45.481, 45.549), (60.451, 57.159, 57.306), (72.792, 68.791, 69.001),
           (85.388, 80.686, 80.918), (97.821, 92.416, 92.676), (110.195, 104.095, 104.423),
           (122.238, 115.433, 115.710)]
LLVMPIPE = {("blend-unsorted", 16): 30, ("blend-unsorted", 64): 115, ("wboit", 16): 40,
            ("wboit", 64): 130, ("peel", 16): 1100, ("peel", 64): 1100}


def medians(path):
    rows = {}
    for b in json.load(open(path))["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        rows[b["run_name"]] = b
    return rows


def args(name):
    return {k: int(v) for k, v in re.findall(r"(\w+):(\d+)", name)}


def main():
    rows = medians(sys.argv[1])
    t51 = {}
    for name, b in rows.items():
        if name.startswith("BM_Table51/"):
            a = args(name)
            t51[(a["scene"], a["mode"])] = b
    modes = ["opaque", "additive", "blend-unsorted", "sorted-object-zwrite", "multiplicative"]
    print("Seed 002 Table 5.1 (1024x1024, 2 threads, median ms; seed 002's GPU frame times in "
          "brackets):\n")
    print("| mode | wide | deep | deep-occluded | deep-occluded shaded fragments |")
    print("| --- | ---: | ---: | ---: | ---: |")
    for m in range(15):
        label = modes[m] if m < 5 else f"peel ({m - 4})"
        seed = SEED002[modes[m]] if m < 5 else PEEL002[m - 5]
        cells = [f"{t51[(s, m)]['real_time']:.1f} [{seed[s]:.1f}]" for s in range(3)]
        shaded = t51[(2, m)]["depth_passed"]
        print(f"| `{label}` | " + " | ".join(cells) + f" | {shaded:.0f} |")
    print("\nPlanes at 1024x1024 (median ms; llvmpipe's figure for orientation):\n")
    print("| strategy | planes-16, 1 thread | planes-16, 2 threads | planes-64, 1 thread | "
          "planes-64, 2 threads | llvmpipe 16 / 64 |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    names = ["blend-unsorted", "wboit", "peel (16 passes)", "dual-peel (16 layers, 9 passes)"]
    for s in range(4):
        cells = []
        for n in (16, 64):
            for t in (1, 2):
                b = rows[f"BM_Planes/strategy:{s}/n:{n}/threads:{t}/real_time"]
                cells.append(f"{b['real_time']:.1f}")
        key = names[s].split()[0]
        ll = f"{LLVMPIPE[(key, 16)]} / {LLVMPIPE[(key, 64)]}" if (key, 16) in LLVMPIPE else "-"
        print(f"| `{names[s]}` | " + " | ".join(cells) + f" | {ll} |")
    print("\nSeed 001 Fig. 4.7: ppll-postsort on planes-N at 1024x1024, 2 threads:\n")
    print("| N | ms | ms per layer |")
    print("| ---: | ---: | ---: |")
    for n in range(1, 33):
        b = rows[f"BM_Figure47/n:{n}/real_time"]
        print(f"| {n} | {b['real_time']:.1f} | {b['real_time'] / n:.2f} |")
    print("\nSeed 001 Fig. 4.6: the frames of particles-approach (512x512, 2 threads, median ms; "
          "fragments stored per pixel):\n")
    strategies = ["sorted-object", "wboit", "ppll-postsort"]
    print("| frame | " + " | ".join(f"`{s}` ms" for s in strategies) + " | fragments / pixel |")
    print("| ---: | " + " | ".join("---:" for _ in strategies) + " | ---: |")
    for f in range(10):
        bs = [rows[f"BM_Figure46/strategy:{s}/frame:{f}/real_time"] for s in range(3)]
        print(f"| {f} | " + " | ".join(f"{b['real_time']:.1f}" for b in bs) +
              f" | {bs[2]['fragments_per_pixel']:.3f} |")


if __name__ == "__main__":
    main()
