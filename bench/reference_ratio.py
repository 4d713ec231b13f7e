#!/usr/bin/env python3
"""The ground truth's time against the fastest exact raster strategy's, in one run.

For each scene, `oitref reference` and `oitref render` with each exact A-buffer strategy run
one after the other, round after round, on the same thread count and resolution; a figure is
the median of the rounds' `ms.total` (one cold frame per process: the geometry stages, the
covers and BVH or the tiles, and the image). A strategy that warns (its post-sort array or its
pool too small for the scene) was not exact there and is left out. Prints the reference's time
over the fastest exact strategy's (issue 19's target: at most 2x on hairball and engine).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

EXACT = ["presort-lf", "presort-lf-bp", "ppll-postsort", "ppll-postmerge16"]


def total_ms(oitref, command, scene, extra, out):
    args = [oitref, command, "--scene", scene, "--out", out, "--quiet", *extra]
    result = subprocess.run(args, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"failed: {' '.join(args)}\n{result.stderr}")
    name = "reference" if command == "reference" else extra[extra.index("--strategy") + 1]
    with open(os.path.join(out, name + ".json")) as f:
        stats = json.load(f)
    return stats["ms"]["total"], stats.get("warnings", [])


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--oitref", default="build/app/oitref")
    p.add_argument("--scenes", default="hairball,engine")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--size", type=int, default=1024)
    args = p.parse_args()
    common = ["--threads", str(args.threads), "--width", str(args.size), "--height",
              str(args.size)]
    out = tempfile.mkdtemp(prefix="oitref-reference-ratio-")
    print(f"| scene | reference ms | fastest exact strategy | its ms | reference / fastest |")
    print("| --- | ---: | --- | ---: | ---: |")
    for scene in args.scenes.split(","):
        reference, strategies, warned = [], {s: [] for s in EXACT}, {}
        for r in range(args.rounds):
            steps = [lambda: reference.append(total_ms(args.oitref, "reference", scene, common,
                                                       out)[0])]
            for s in EXACT:
                def run(s=s):
                    ms, warnings = total_ms(args.oitref, "render", scene,
                                            ["--strategy", s, *common], out)
                    strategies[s].append(ms)
                    if warnings:
                        warned[s] = warnings
                steps.append(run)
            for step in (steps if r % 2 == 0 else steps[::-1]):
                step()
        # A strategy that warned (a post-sort array or a pool too small) was not exact here.
        for s, warnings in warned.items():
            print(f"{scene}: {s} left out, it warned: {warnings[0]}", file=sys.stderr)
        exact = [s for s in EXACT if s not in warned]
        best = min(exact, key=lambda s: statistics.median(strategies[s]))
        ref_ms, best_ms = statistics.median(reference), statistics.median(strategies[best])
        print(f"| {scene} | {ref_ms:.0f} | `{best}` | {best_ms:.0f} | {ref_ms / best_ms:.2f}x |",
              flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
