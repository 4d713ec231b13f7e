#!/usr/bin/env python3
"""RESULTS.md's light-culling tables from bench/light_bench's JSON output (medians).

usage: bench/light_report.py light.json
"""
import json
import re
import sys

CULLINGS = ["none", "raster", "analytic"]


def medians(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"]
        args = dict(re.findall(r"(\w+):(\d+)", name))
        out[(name.split("/")[0], tuple(sorted(args.items())))] = b
    return out


def main():
    runs = medians(sys.argv[1])

    def get(bench, **args):
        key = (bench, tuple(sorted((k, str(v)) for k, v in args.items())))
        return runs.get(key)

    print("| lights | culling | ms / frame | light culling ms | stage 2 ms | lights per cell (mean / max) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for lights in (1, 4, 16, 64, 256, 1024):
        for c, name in enumerate(CULLINGS):
            b = get("BM_LightCulling", lights=lights, culling=c)
            if not b:
                continue
            print(f"| {lights} | {name} | {b['real_time']:.1f} | {b['light_culling_ms']:.2f} | "
                  f"{b['stage2_ms']:.1f} | {b['lights_per_cell']:.2f} / {b['max_lights_per_cell']:.0f} |")
    print()
    print("| cell px | culling | ms / frame | light culling ms | stage 2 ms | lights per cell (mean / max) |")
    print("| --- | --- | --- | --- | --- | --- |")
    for cell in (8, 16, 32, 64):
        for c, name in enumerate(CULLINGS):
            b = get("BM_LightCellSize", cell=cell, culling=c)
            if not b:
                continue
            print(f"| {cell} | {name} | {b['real_time']:.1f} | {b['light_culling_ms']:.2f} | "
                  f"{b['stage2_ms']:.1f} | {b['lights_per_cell']:.2f} / {b['max_lights_per_cell']:.0f} |")


if __name__ == "__main__":
    main()
