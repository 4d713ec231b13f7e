#!/usr/bin/env python3
"""Prints a Markdown table of the medians in Google Benchmark JSON files.

usage: bench/summarize.py FILE.json [FILE.json ...]
Columns: the benchmark, then per file the median wall time per frame and the median
fragments/s (and triangles/s where the benchmark reports them).
"""
import json
import sys


def medians(path):
    with open(path) as f:
        data = json.load(f)
    rows = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        rows[b["run_name"]] = b
    return data["context"], rows


def main(paths):
    loaded = [(p, *medians(p)) for p in paths]
    names = list(loaded[0][2].keys())
    header = ["benchmark"]
    for p, _, _ in loaded:
        header += [f"{p} ms", f"{p} Gfrag/s", f"{p} Mtri/s"]
    print("| " + " | ".join(header) + " |")
    print("|" + " --- |" * len(header))
    for n in names:
        cells = [n]
        for _, _, rows in loaded:
            b = rows.get(n)
            if not b:
                cells += ["", "", ""]
                continue
            cells += [f"{b['real_time']:.2f}", f"{b['fragments/s'] / 1e9:.3f}",
                      f"{b['triangles/s'] / 1e6:.2f}"]
        print("| " + " | ".join(cells) + " |")
    ctx = loaded[0][1]
    print(f"\nmachine: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
          f"date {ctx.get('date')}")


if __name__ == "__main__":
    main(sys.argv[1:])
