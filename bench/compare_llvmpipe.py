#!/usr/bin/env python3
"""oitref against Mesa's llvmpipe on the same workloads, in one run on one machine.

For each row of the table, the two programs run alternately, round after round (which goes
first alternates too): oitref's bench/peer_workloads and bench/peers/llvmpipe's llvmpipe_peer,
each rendering F timed frames after W untimed ones and printing their times. A row's figure is
the median over the rounds of each run's median frame. Each program's last frame is written as
an EXR and compared with `oitref compare` at the peer's tolerance (its storage formats' rounding),
so the two are known to do the same work. bench/compare_llvmpipe.sh builds both and calls this.

Prints the ratio table (llvmpipe time / oitref time: how many times faster oitref is) as
Markdown and writes every run as JSON (--json).
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
from datetime import date

# (row name, scene args shared by both, oitref strategies (the fastest is taken), oitref options,
#  llvmpipe workload, llvmpipe args)
def rows(ns):
    out = []
    for n in ns:
        planes = ["--scene", "planes", "--n", str(n), "--order", "b2f"]
        for gl, ours in [("opaque", "opaque"), ("blend", "blend-unsorted"),
                         ("additive", "additive"), ("multiplicative", "multiplicative"),
                         ("wboit", "wboit"), ("wboit-prepass", "wboit-prepass")]:
            out.append((f"{gl} planes-{n}", planes, [ours], [], gl, []))
        out.append((f"peel K=16 planes-{n}", planes, ["peel"], ["peel-layers=16"], "peel",
                    ["--layers", "16"]))
        for order in ["b2f", "f2b"]:
            scene = ["--scene", "planes", "--n", str(n), "--order", order]
            out.append((f"A-buffer vs PPLL planes-{n} {order}", scene,
                        ["presort-lf", "presort-lf-bp", "ppll-postsort"], [], "ppll", []))
    for gl, ours in [("opaque", "opaque"), ("blend", "blend-unsorted")]:
        out.append((f"{gl} grid (8-pixel triangles)", ["--scene", "grid"], [ours], [], gl, []))
    return out


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            return next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        return platform.machine()


def run_json(command, env=None):
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        sys.exit(f"failed ({result.returncode}): {' '.join(command)}\n{result.stderr}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def compare(oitref, image, reference, tolerance):
    result = subprocess.run([oitref, "compare", "--flip-y", "--fail", repr(tolerance), image,
                             reference], capture_output=True, text=True)
    worst = next((l for l in result.stdout.splitlines() if l.startswith("max abs error")), "")
    return result.returncode == 0, worst


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--oitref-build", default="build", help="oitref's build folder")
    p.add_argument("--peer", default="build/peer-llvmpipe/llvmpipe_peer")
    p.add_argument("--rounds", type=int, default=3)
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--warmup", type=int, default=2)
    p.add_argument("--threads", type=int, default=2, help="both: oitref --threads, LP_NUM_THREADS")
    p.add_argument("--scaling", action="store_true",
                   help="also time oitref on 1 thread: the 1 -> 2 thread speed-up")
    p.add_argument("--n", default="16,64", help="planes sizes")
    p.add_argument("--only", default="",
                   help="run only the rows whose name contains one of these (comma-separated)")
    p.add_argument("--json", default="", help="write every run here")
    p.add_argument("--simd", default="", help="oitref's SIMD target (peer_workloads --simd)")
    args = p.parse_args()

    ours_bin = os.path.join(args.oitref_build, "bench", "peer_workloads")
    oitref_cli = os.path.join(args.oitref_build, "app", "oitref")
    gl_env = dict(os.environ, LIBGL_ALWAYS_SOFTWARE="1", LP_NUM_THREADS=str(args.threads))
    timing = ["--frames", str(args.frames), "--warmup", str(args.warmup)]
    simd = ["--simd", args.simd] if args.simd else []
    selected = [r for r in rows([int(n) for n in args.n.split(",")]) if any(o in r[0] for o in args.only.split(","))]
    images = tempfile.mkdtemp(prefix="oitref-llvmpipe-")
    log = {"date": str(date.today()), "machine": cpu_name(),
           "cpus": os.cpu_count(), "threads": args.threads, "rounds": args.rounds,
           "frames": args.frames, "rows": []}

    table = []
    for name, scene, strategies, options, workload, gl_args in selected:
        option_args = [a for o in options for a in ("--option", o)]
        times = {s: [] for s in strategies}
        times_1 = {s: [] for s in strategies}
        gl_times, gl_run = [], None
        for r in range(args.rounds):
            def ours(threads, store):
                for s in strategies:
                    image = os.path.join(images, f"oitref-{s}.exr")
                    run = run_json([ours_bin, *scene, "--strategy", s, *option_args, "--threads",
                                    str(threads), *timing, *simd, "--image", image])
                    log["oitref_simd"] = run["simd"]
                    store[s].append(run["median_ms"])

            def gl():
                nonlocal gl_run
                gl_run = run_json([args.peer, *scene, "--workload", workload, *gl_args, *timing,
                                   "--image", os.path.join(images, "llvmpipe.exr")], env=gl_env)
                gl_times.append(gl_run["median_ms"])

            steps = [lambda: ours(args.threads, times), gl]
            if args.scaling:
                steps.append(lambda: ours(1, times_1))
            for step in (steps if r % 2 == 0 else steps[::-1]):
                step()
        best = min(strategies, key=lambda s: statistics.median(times[s]))
        ours_ms = statistics.median(times[best])
        gl_ms = statistics.median(gl_times)
        ok, worst = compare(oitref_cli, os.path.join(images, "llvmpipe.exr"),
                            os.path.join(images, f"oitref-{best}.exr"), gl_run["tolerance"])
        scaling = statistics.median(times_1[best]) / ours_ms if args.scaling else None
        table.append((name, best, ours_ms, gl_ms, gl_ms / ours_ms, scaling, ok))
        log["rows"].append({"row": name, "oitref_strategy": best, "oitref_ms": times,
                            "oitref_1_thread_ms": times_1 if args.scaling else None,
                            "llvmpipe_ms": gl_times, "llvmpipe": gl_run["peer"],
                            "llvmpipe_note": gl_run["note"], "tolerance": gl_run["tolerance"],
                            "images_match": ok, "worst": worst})
        print(f"{name}: oitref {best} {ours_ms:.1f} ms, llvmpipe {gl_ms:.1f} ms, "
              f"{gl_ms / ours_ms:.2f}x, images {'match' if ok else 'DIFFER: ' + worst}",
              file=sys.stderr, flush=True)

    print(f"\n{log['date']}, {log['machine']}, {log['cpus']} CPUs, 1024x1024, {args.threads} "
          f"threads, median of {args.rounds} alternating rounds of {args.frames} frames; "
          f"oitref's SIMD target {log.get('oitref_simd', '?')}; "
          f"{gl_run['peer'] if gl_run else ''}\n")
    header = "| workload | oitref strategy | oitref ms | llvmpipe ms | llvmpipe / oitref |"
    rule = "| --- | --- | ---: | ---: | ---: |"
    if args.scaling:
        header += " oitref 1 -> 2 threads |"
        rule += " ---: |"
    print(header + " images |\n" + rule + " --- |")
    for name, best, ours_ms, gl_ms, ratio, scaling, ok in table:
        line = f"| {name} | `{best}` | {ours_ms:.1f} | {gl_ms:.1f} | {ratio:.2f}x |"
        if args.scaling:
            line += f" {scaling:.2f}x |"
        print(line + (" match |" if ok else " **differ** |"))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(log, f, indent=1)
    return 0 if all(row[-1] for row in table) else 1


if __name__ == "__main__":
    sys.exit(main())
