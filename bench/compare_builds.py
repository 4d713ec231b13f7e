#!/usr/bin/env python3
"""Frame time of two oitref builds side by side: each (scene, strategy) rendered by build A and
build B alternately, REPEAT times each, in one run on one machine; prints the median frame time
of each and the ratio B / A as a markdown table (and CSV with --csv).

    python3 bench/compare_builds.py OLD/oitref NEW/oitref [--repeat 5] [--threads 2]

The frame time is the `ms` column `oitref render` prints (the whole frame: vertex stage to
resolve). Alternating A and B spreads the machine's noise over both."""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile

CASES = [("engine", "opaque"), ("engine", "blend-unsorted"), ("engine", "wboit"),
         ("engine", "peel"), ("engine", "presort-lf"), ("engine", "ppll-postsort"),
         ("deep", "presort-lf*"), ("deep", "dual-peel"), ("hairball", "presort-lf"),
         ("hairball", "wboit")]


def frame_ms(oitref, scene, strategy, threads, out):
    r = subprocess.run([oitref, "render", "--scene", scene, "--strategy", strategy, "--threads",
                        str(threads), "--quiet", "--out", out], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{oitref} {scene} {strategy}: {r.stderr}")
    for line in r.stdout.splitlines():
        f = line.split()
        if len(f) >= 3 and f[0] == strategy:
            return float(f[2])
    sys.exit(f"no frame time in: {r.stdout}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--csv", action="store_true")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scene, strategy in CASES:
            times = {"a": [], "b": []}
            for _ in range(args.repeat):
                for key in ("a", "b"):
                    out = os.path.join(tmp, key)
                    times[key].append(frame_ms(getattr(args, key), scene, strategy, args.threads,
                                               out))
            ma, mb = statistics.median(times["a"]), statistics.median(times["b"])
            rows.append((scene, strategy, ma, mb, mb / ma))
    if args.csv:
        print("scene,strategy,a_ms,b_ms,ratio")
        for r in rows:
            print(f"{r[0]},{r[1]},{r[2]:.2f},{r[3]:.2f},{r[4]:.3f}")
        return
    print(f"| scene | strategy | A ms | B ms | B / A |\n| --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| `{r[0]}` | `{r[1]}` | {r[2]:.1f} | {r[3]:.1f} | {r[4]:.3f} |")


if __name__ == "__main__":
    main()
