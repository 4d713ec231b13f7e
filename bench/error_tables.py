#!/usr/bin/env python3
"""Error of every strategy against the ground truth on every catalogue scene, from
`oitref validate`, as the markdown tables of docs/error-tables.md.

    python3 bench/error_tables.py [--oitref build/app/oitref] [--size 256] [--threads 2] > docs/error-tables.md

Each scene is validated at SIZE x SIZE (the recorded regression figures of
tests/reference/recorded_errors.h are at 128x128). Every registered strategy is listed, with
its default options."""
import argparse
import subprocess
import sys

from validate_table import validate

SCENES = ["planes", "planes:order=f2b", "cyclic-triangles", "intersecting", "three-objects",
          "three-objects:two_sided=true", "half-moon", "three-meshes-pan", "wide", "deep",
          "deep-occluded", "particles", "particles:smoke_z=-1", "particles-approach", "engine", "atrium",
          "many-lights", "hairball"]


def strategies(oitref):
    out = subprocess.run([oitref, "list"], capture_output=True, text=True, check=True).stdout
    ids, listing = [], False
    for line in out.splitlines():
        if line == "strategies:":
            listing = True
        elif listing and line.startswith("  "):
            ids.append(line.split()[0])
        else:
            listing = False
    return ids


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--oitref", default="build/app/oitref")
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--scenes", nargs="*", default=SCENES)
    args = ap.parse_args()
    print(f"Measured with `python3 bench/error_tables.py --size {args.size}` (`oitref validate` at "
          f"{args.size}x{args.size}, {args.threads} threads). Columns: max abs error, mean abs "
          "error, RMSE, PSNR (dB), share of pixels with a channel off by more than 1/255, frame "
          "time (ms, one frame: compare within a table only), memory per pixel a GPU would need "
          "(Strategy::bytesPerPixel). `peel` and `dual-peel` peel every layer; "
          "`ppll-postsort` keeps 64 fragments; the * variants stop at saturation 0.98; `kbuffer` "
          "keeps 8 (tail-blend), `mlab` 4 layers, `mlab-bucket` 4 buckets of 2 layers, `hybrid` 4 "
          "fragments, `adaptive` 8 nodes, `mboit` 4 power moments in float32 (overestimation "
          "0.25), `stochastic` 16 samples.\n")
    ids = strategies(args.oitref)
    for scene in args.scenes:
        rows = {r["strategy"]: r for r in validate(args.oitref, scene, args.size, args.threads)}
        print(f"### {scene}\n")
        print("| strategy | max abs | mean abs | RMSE | PSNR | > 1/255 | ms | B/pixel | class |")
        print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
        for s in ids:
            if s in rows:
                r = rows[s]
                print(f"| `{s}` | {r['max']:.3g} | {r['mean']:.3g} | {r['rmse']:.3g} | "
                      f"{r['psnr']} | {r['over255']:.2f} % | {r['ms']:.1f} | {r['bytes']:.0f} | "
                      f"{r['class']} {r['result']} |")
        print()
        sys.stdout.flush()


if __name__ == "__main__":
    main()
