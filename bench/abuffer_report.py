#!/usr/bin/env python3
"""Turns abuffer_bench's JSON (with --benchmark_repetitions and aggregates) into the tables of
bench/RESULTS.md, and writes seed 000 Fig. 10's curves as CSV and an SVG plot.

    build/bench/abuffer_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \\
        --benchmark_out_format=json --benchmark_out=abuffer.json
    bench/abuffer_report.py abuffer.json --csv fig10.csv --svg fig10.svg
"""
import argparse
import json
import re

VARIANTS = ["ppll-postsort", "ppll-postmerge16", "presort-lf", "presort-lf*",
            "presort-lf-merge2", "presort-lf-merge2*", "presort-cs", "presort-cs*",
            "blend-unsorted", "presort-lf-bp"]
ORDERS = ["b2f", "f2b"]
TABLE1_SCENES = ["Dragons (wide)", "Sponza stand-in (engine)", "Hairball, view 1",
                 "Hairball, view 2 (inside)"]
SEED_ORDER = [2, 3, 5, 6, 7, 0, 1]  # seed 000 Table 1's row order
ALPHAS = [0.5, 0.8]


def medians(path):
    """{(benchmark, args...): entry} for the median aggregates."""
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        name = b["run_name"]
        family = name.split("/")[0]
        args = tuple(int(v) for v in re.findall(r":(\d+)", name))
        out[(family,) + args] = b
    return out


def planes_table(m):
    rows = ["| variant | N | order | threads | ms / frame | M fragments/s | stage 1 ms | "
            "stage 2 ms |", "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for v, name in enumerate(VARIANTS):
        for n in (16, 64):
            for o, order in enumerate(ORDERS):
                for t in (1, 2):
                    b = m.get(("BM_ABufferPlanes", v, n, o, t))
                    if not b:
                        continue
                    rows.append(f"| `{name}` | {n} | {order} | {t} | {b['real_time']:.1f} | "
                                f"{b['fragments/s'] / 1e6:.1f} | {b['stage1_ms']:.1f} | "
                                f"{b['stage2_ms']:.1f} |")
    return "\n".join(rows)


def table1(m, threads):
    head = "| variant | " + " | ".join(f"{s} 1st / 2nd / total" for s in TABLE1_SCENES) + " |"
    rows = [head, "| --- |" + " --- |" * len(TABLE1_SCENES)]
    frag = ["fragments"]
    for s in range(len(TABLE1_SCENES)):
        b = m.get(("BM_Table1", 2, s, threads))
        frag.append(f"{b['fragments'] / 1e6:.2f} M" if b else "-")
    rows.append("| " + " | ".join(frag) + " |")
    for v in SEED_ORDER:
        cells = [f"`{VARIANTS[v]}`"]
        for s in range(len(TABLE1_SCENES)):
            b = m.get(("BM_Table1", v, s, threads))
            if not b:
                cells.append("-")
                continue
            note = " (overflow)" if b.get("dropped_overflow", 0) > 0 else ""
            cells.append(f"{b['stage1_ms']:.0f} / {b['stage2_ms']:.0f} / "
                         f"{b['real_time']:.0f}{note}")
        rows.append("| " + " | ".join(cells) + " |")
    return "\n".join(rows)


def figure10(m):
    points = []
    for o, order in enumerate(ORDERS):
        for a, alpha in enumerate(ALPHAS):
            for key, b in sorted(m.items()):
                if key[:3] == ("BM_Figure10", o, a):
                    points.append((order, alpha, key[3], b["real_time"],
                                   b["steps_per_insertion"], b["stored"],
                                   b["rejected_saturation"], b["rejected_zcull"]))
    return points


def write_csv(points, path):
    with open(path, "w") as f:
        f.write("order,alpha,n,ms,steps_per_insertion,stored,rejected_saturation,"
                "rejected_zcull\n")
        for p in points:
            f.write(",".join(str(v) for v in p) + "\n")


def write_svg(points, path):
    w, h, pad = 640, 400, 50
    n_max = max(p[2] for p in points)
    ms_max = max(p[3] for p in points) * 1.05
    colours = {("b2f", 0.5): "#1f77b4", ("f2b", 0.5): "#ff7f0e",
               ("b2f", 0.8): "#6baed6", ("f2b", 0.8): "#fdae6b"}

    def xy(n, ms):
        return pad + (w - 2 * pad) * n / n_max, h - pad - (h - 2 * pad) * ms / ms_max

    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
             'font-family="sans-serif" font-size="12">',
             f'<rect width="{w}" height="{h}" fill="white"/>',
             f'<line x1="{pad}" y1="{h - pad}" x2="{w - pad}" y2="{h - pad}" stroke="black"/>',
             f'<line x1="{pad}" y1="{pad}" x2="{pad}" y2="{h - pad}" stroke="black"/>',
             f'<text x="{w / 2}" y="{h - 12}" text-anchor="middle">planes N</text>',
             f'<text x="14" y="{h / 2}" transform="rotate(-90 14 {h / 2})" '
             'text-anchor="middle">ms / frame (presort-lf*, 1024x1024, 2 threads)</text>']
    for n in range(0, n_max + 1, 16):
        x, _ = xy(n, 0)
        parts.append(f'<text x="{x}" y="{h - pad + 16}" text-anchor="middle">{n}</text>')
    for k in range(5):
        ms = ms_max * k / 4
        _, y = xy(0, ms)
        parts.append(f'<text x="{pad - 6}" y="{y + 4}" text-anchor="end">{ms:.0f}</text>')
    for i, (key, colour) in enumerate(colours.items()):
        series = sorted((p[2], p[3]) for p in points if (p[0], p[1]) == key)
        if not series:
            continue
        line = " ".join(f"{x:.1f},{y:.1f}" for x, y in (xy(n, ms) for n, ms in series))
        parts.append(f'<polyline points="{line}" fill="none" stroke="{colour}" '
                     'stroke-width="2"/>')
        parts.append(f'<text x="{pad + 10}" y="{pad + 14 * i}" fill="{colour}">'
                     f'{key[0]}, opacity {int(key[1] * 100)} %</text>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("json")
    ap.add_argument("--csv", help="write Fig. 10's points here")
    ap.add_argument("--svg", help="write Fig. 10's plot here")
    args = ap.parse_args()
    m = medians(args.json)
    print("## planes\n\n" + planes_table(m) + "\n")
    for t in (1, 2):
        print(f"## Table 1, {t} thread{'s' if t > 1 else ''} (ms: stage 1 / stage 2 / total)\n")
        print(table1(m, t) + "\n")
    points = figure10(m)
    if points:
        print("## Figure 10\n\n| order | opacity | N | ms | steps / insertion | stored |")
        print("| --- | --- | --- | --- | --- | --- |")
        for p in points:
            print(f"| {p[0]} | {p[1]} | {p[2]} | {p[3]:.1f} | {p[4]:.2f} | {p[5]:.0f} |")
        if args.csv:
            write_csv(points, args.csv)
        if args.svg:
            write_svg(points, args.svg)


if __name__ == "__main__":
    main()
