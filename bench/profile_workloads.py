#!/usr/bin/env python3
"""Where the time goes: each llvmpipe-comparison workload profiled on one core, against its floor.

For every row of bench/compare_llvmpipe.py (oitref's side only), on one thread pinned to one CPU:
the median frame, the stages (vertex, set-up, binning, tiles), ns and cycles per generated
fragment, the A-buffer's two stages, and, with perf, the share of the frame's samples in each
part of the code. The floor is the least time the work could take on this machine: the work's
float operations and bytes per fragment (FLOOR below, counted from the kernels) against the
clock, float throughput and L2 bandwidth bench/machine_limits measures in the same run; each
figure is then stated as the floor's fraction of it. Prints a markdown table; --json keeps all.
The frame's time is the median frame's; the stages' (geometry: vertex, set-up, sort, binning;
the A-buffer's stage 1 and 2) are the last frame's.

    python3 bench/profile_workloads.py [--frames 5] [--cpu 1] [--only peel,wboit] [--no-perf]
"""
import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_llvmpipe import cpu_name, rows  # noqa: E402  (the same workloads)

# Float operations and bytes one generated fragment needs at least, from the kernels
# (oit/framebuffer_rows.cpp, oit/abuffer_*.h): its window depth from the row's edge values
# (2 edges in double, 2 products by the inverse area, the plane's 2 products and 2 sums: 10),
# the depth test (1 compare per key field that decides, counted as 1), and what the strategy
# does to its pixel. Bytes are the tile state read and written, in L2 (a 64x64 tile of every
# target fits). A model of the necessary work, not of the instructions the kernels run.
DEPTH = 10
FLOOR = {
    # colour and key written (16 + 12 B), key depth read (4)
    "opaque": (DEPTH + 1, 32, "depth, test, colour and key written"),
    # over: 1 - a, 4 products, 4 sums; colour read and written, count read and written, key read
    "blend-unsorted": (DEPTH + 1 + 9, 4 + 32 + 8, "depth, test, over into the colour, count"),
    "additive": (DEPTH + 1 + 7, 4 + 32 + 8, "depth, test, rgb * a added, count"),
    "multiplicative": (DEPTH + 1 + 7, 4 + 32 + 8, "depth, test, colour scaled, count"),
    # view depth (perspective: 3 products, 2 sums, 1 reciprocal, 1 product), weight (~10),
    # 5 products and 5 sums into accumulation and revealage
    "wboit": (DEPTH + 1 + 7 + 10 + 10, 4 + 32 + 8 + 8,
              "depth, test, view depth, weight, accumulation and revealage, count"),
    # Two passes, each fragment generated in both, so per generated fragment the mean of the
    # pre-pass (depth, 2 tests, the view depth of the nearest: 19 flops; opaque and nearest
    # depths read, nearest window and view depth written: 16 B) and the accumulation (wboit's
    # with the two relative depths: 40 flops, 60 B with the nearest's read)
    "wboit-prepass": ((DEPTH + 2 + 7 + DEPTH + 1 + 7 + 10 + 10 + 2) / 2, (16 + 60) / 2,
                      "per pass: the pre-pass, or wboit's accumulation past the nearest"),
    # per pass and fragment: depth, 2 tests (peeled and nearest depths read); the candidate's
    # key and triangle written is rarer than that and left out
    "peel": (DEPTH + 2, 8, "per pass: depth, both tests"),
    # geometry pass: depth, cull test (8 B read), the record's head written (16), the pixel's
    # head read and written (16), its length (8); resolve: link and record read (24), over (9)
    "presort-lf": (DEPTH + 1 + 9, 8 + 16 + 16 + 8 + 24,
                   "insertion (cull test, record, head, length), then walk and over"),
    "presort-lf-bp": (DEPTH + 1 + 9, 8 + 16 + 24 + 8 + 24,
                      "as presort-lf, with the tail link read and written"),
    "ppll-postsort": (DEPTH + 1 + 9, 8 + 16 + 16 + 8 + 24 + 16,
                      "push in front, then copy, sort and over (the sort's moves left out)"),
}

# Which part of the code a sample's function belongs to, first match wins; `name` is the
# function's qualified name without template arguments and parameters.
PARTS = [
    ("start-up", lambda dso, name, k: dso.startswith("ld-linux")),
    ("kernel", lambda dso, name, k: k == "k"),
    ("SIMD row kernels",
     lambda dso, name, k: re.search(r"::N_[A-Z0-9_]+::", name) is not None
     or name.endswith("Row")),
    ("A-buffer resolve",
     lambda dso, name, k: name.endswith("::resolveWith")),
    ("rasterizer (rows, per fragment)",
     lambda dso, name, k: name.endswith(("::rasterizeTriangle", "::writeRuns", "::place",
                                         "::writeRow", "::rasterizeTile"))),
    ("tile set-up, clear, store, composite",
     lambda dso, name, k: name.endswith(("::renderTile", "::store", "::clearTile", "::cleared",
                                         "::fill", "::insert", "::resolve"))),
    ("allocation (libc), frame set-up",
     lambda dso, name, k: name.endswith("Renderer::render") or dso.startswith("libc")),
    ("geometry (vertex, set-up, binning)",
     lambda dso, name, k: name.endswith(("::setupChunk", "::setupTriangle", "::binTriangles",
                                         "::insideAllPlanes", "::clipTriangle",
                                         "::runVertexStage", "::runGeometryStage",
                                         "::triangleMayCoverRect"))),
]


def bare(symbol):
    """The symbol's qualified name without its template arguments and parameters."""
    out, depth = [], 0
    for ch in symbol.split(" [clone")[0]:
        if ch in "<(":
            depth += 1
        elif ch in ">)":
            depth -= 1
        elif depth == 0:
            out.append(ch)
    return "".join(out).strip()


def run_json(command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"failed ({result.returncode}): {' '.join(command)}\n{result.stderr}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def perf_parts(command):
    """Shares of the samples of `command` (under perf record) by PARTS, of those after the
    process's start-up (the dynamic linker's); None without perf."""
    if not shutil.which("perf"):
        return None
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "perf.data")
        record = subprocess.run(["perf", "record", "-q", "-o", data, "--", *command],
                                capture_output=True, text=True)
        if record.returncode != 0:
            return None
        report = subprocess.run(["perf", "report", "-i", data, "--no-children", "--stdio",
                                 "--sort", "dso,symbol", "--percent-limit", "0"],
                                capture_output=True, text=True).stdout
    parts = {name: 0.0 for name, _ in PARTS}
    parts["other"] = 0.0
    line = re.compile(r"^\s+([\d.]+)%\s+(\S+)\s+\[(.)\]\s+(.*)$")
    for text in report.splitlines():
        m = line.match(text)
        if not m:
            continue
        share, dso, kind = float(m.group(1)), m.group(2), m.group(3)
        sym = re.sub(r"\s+-\s+-\s*$", "", m.group(4)).strip()  # perf's empty columns after it
        name = next((n for n, test in PARTS if test(dso, bare(sym), kind)), "other")
        parts[name] += share
    startup = parts.pop("start-up")
    return {k: 100 * v / (100 - startup) for k, v in parts.items()} if startup < 100 else None


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--oitref-build", default="build")
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--cpu", type=int, default=1, help="the CPU the runs are pinned to")
    p.add_argument("--n", default="16,64", help="planes sizes")
    p.add_argument("--only", default="", help="rows whose name contains one of these")
    p.add_argument("--no-perf", action="store_true")
    p.add_argument("--json", default="")
    args = p.parse_args()

    build = args.oitref_build
    pin = ["taskset", "-c", str(args.cpu)] if shutil.which("taskset") else []
    limits = run_json([*pin, os.path.join(build, "bench", "machine_limits"), "--threads", "1"])
    hz = limits["clock_ghz"] * 1e9
    flops_per_s = limits["gflops_core"] * 1e9
    l2_bytes_per_s = min(limits["read_gbs"]["256 KiB"][0], limits["write_gbs"]["256 KiB"][0]) * 1e9
    ours = os.path.join(build, "bench", "peer_workloads")
    log = {"machine": cpu_name(), "limits": limits, "rows": []}
    table = []
    for name, scene, strategies, options, _, _ in rows([int(n) for n in args.n.split(",")]):
        if args.only and not any(o in name for o in args.only.split(",")):
            continue
        for strategy in strategies:
            def command(frames):
                return [*pin, ours, *scene, "--strategy", strategy,
                        *[a for o in options for a in ("--option", o)], "--threads", "1",
                        "--frames", str(frames), "--warmup", "1"]
            run = run_json(command(args.frames))
            # About 3 s of frames under perf, so that the process's start-up (loading, the first
            # frame's page faults) is a few per cent of the samples.
            perf_frames = min(200, max(3, math.ceil(3000 / run["median_ms"])))
            parts = None if args.no_perf else perf_parts(command(perf_frames))
            ms = run["median_ms"]
            frags = run["fragments"]
            ns = ms * 1e6 / frags
            flops, nbytes, what = FLOOR[strategy]
            floor_ns = max(flops / flops_per_s, nbytes / l2_bytes_per_s) * 1e9
            report = run.get("report", {})
            row = {"row": name, "strategy": strategy, "ms": ms, "fragments": frags,
                   "triangles": run["triangles"], "stages_ms": run["stages_ms"],
                   "ns_per_fragment": ns, "cycles_per_fragment": ns * 1e-9 * hz,
                   "floor_ns": floor_ns, "floor_fraction": floor_ns / ns, "floor_work": what,
                   "floor_flops": flops, "floor_bytes": nbytes, "perf": parts,
                   "stage1_ms": report.get("stage1_ms"), "stage2_ms": report.get("stage2_ms")}
            log["rows"].append(row)
            table.append(row)
            print(f"{name} {strategy}: {ms:.1f} ms, {ns:.2f} ns/fragment, floor {floor_ns:.2f} ns",
                  file=sys.stderr, flush=True)

    print(f"\n{log['machine']}, 1 thread on CPU {args.cpu}, 1024x1024, median of {args.frames} "
          f"frames; measured: clock {limits['clock_ghz']:.2f} GHz, {limits['gflops_core']:.1f} "
          f"GFLOP/s a core, L2 {l2_bytes_per_s * 1e-9:.0f} GB/s a core\n")
    print("| workload | strategy | ms | M fragments | geometry ms | ns / fragment | "
          "cycles / fragment | floor ns (flops, bytes) | floor / time | where the samples are |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
    for r in table:
        s = r["stages_ms"]
        where = ""
        if r["perf"]:
            top = sorted(((v, k) for k, v in r["perf"].items() if v >= 3), reverse=True)
            where = ", ".join(f"{k} {v:.0f} %" for v, k in top)
        if r["stage1_ms"] is not None:
            where += f"; stage 1 {r['stage1_ms']:.1f} ms, stage 2 {r['stage2_ms']:.1f} ms"
        print(f"| {r['row']} | `{r['strategy']}` | {r['ms']:.1f} | {r['fragments'] / 1e6:.1f} | "
              f"{s['vertex'] + s['setup'] + s['sort'] + s['bin']:.2f} | "
              f"{r['ns_per_fragment']:.2f} | {r['cycles_per_fragment']:.1f} | "
              f"{r['floor_ns']:.2f} ({r['floor_flops']}, {r['floor_bytes']}) | "
              f"{100 * r['floor_fraction']:.0f} % | {where} |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(log, f, indent=1)


if __name__ == "__main__":
    main()
