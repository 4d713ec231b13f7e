#!/usr/bin/env python3
"""Error against memory and against time for every strategy, the figure a user picks a
technique from: each registered strategy with its default options, and the bounded-memory
ones over their size parameter, validated against the ground truth on `deep`, `hairball` and
`engine`, in one run on one machine.

    python3 bench/tradeoff.py [--oitref build/app/oitref] [--size 256] [--threads 2] \\
        [--csv bench/results/tradeoff.csv] [--svg-dir bench/results] [--from-csv]

Each point is one `oitref validate` row: mean abs error, RMSE, PSNR, frame time (ms) and the
memory per pixel a GPU implementation of that frame needs (`B/pixel`, Strategy::bytesPerPixel).
The CSV has every point; one SVG per scene plots mean abs error (log) against memory per pixel
(log) and against frame time, a line through each parameter sweep. Times are comparable only
within one run on one machine. --from-csv redraws the SVGs from the CSV without measuring."""
import colorsys
import csv
import json
import math
import os
import subprocess
import sys

from validate_table import run_arguments, validate

SCENES = ["deep", "hairball", "engine"]


def sweeps(oitref):
    """strategy -> (option, values), one validate run per value: the option that sizes each
    strategy's memory (`sized_by` in `oitref list --json`, declared in the registry beside the
    strategy), over the powers of two in its range up to 32, or over its words."""
    listing = json.loads(subprocess.run([oitref, "list", "--json"], check=True,
                                        capture_output=True, text=True).stdout)
    options = {o["name"]: o for o in listing["options"]}
    result = {}
    for s in listing["strategies"]:
        if not s["sized_by"]:
            continue
        o = options[s["sized_by"]]
        if o["kind"] == "choice":
            values = o["choices"]
        else:
            values = [v for v in (2 ** k for k in range(6)) if max(1, o["min"]) <= v <= o["max"]]
        result[s["id"]] = (o["name"], values)
    return result


def points(args):
    result = []
    for scene in args.scenes:
        for r in validate(args.oitref, scene, args.size, args.threads, "all", []):
            result.append(dict(r, scene=scene, option=""))
        for strategy, (option, values) in sweeps(args.oitref).items():
            for v in values:
                # `opaque` first: a run's first render pays the first touch of the frame's
                # buffers, which the strategies of the "all" run do not.
                for r in validate(args.oitref, scene, args.size, args.threads,
                                  f"opaque,{strategy}", [f"--{option}", str(v)]):
                    if r["strategy"] == strategy:
                        result.append(dict(r, scene=scene, option=f"{option}={v}"))
        print(f"{scene}: {sum(p['scene'] == scene for p in result)} points", file=sys.stderr)
    return result


def sweep_key(option):
    """A point's place in its sweep: the number of "name=value", or 0 for a word (kept in the
    order it was swept)."""
    try:
        return float(option.split("=", 1)[1])
    except ValueError:
        return 0.0


def colours(n):
    """n distinguishable colours: hues evenly around the circle, alternately dark and light."""
    result = []
    for i in range(n):
        r, g, b = colorsys.hsv_to_rgb(i / n, 0.8, 0.55 if i % 2 else 0.85)
        result.append(f"#{int(r * 255):02x}{int(g * 255):02x}{int(b * 255):02x}")
    return result


def write_svg(scene, pts, path):
    """Two panels: error against memory per pixel, and against frame time; log axes; a legend
    at the right. Exact results (error at rounding level) sit on the bottom line."""
    w, h, pad, gap, legend = 1240, 480, 60, 60, 170
    panel = (w - 2 * pad - gap - legend) / 2
    floor = 1e-7  # an exact strategy's error is rounding: drawn at the bottom
    errs = [max(p["mean"], floor) for p in pts]
    lo_e, hi_e = math.log10(min(errs)), math.log10(max(errs))
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
             'font-family="sans-serif" font-size="11">',
             f'<rect width="{w}" height="{h}" fill="white"/>',
             f'<text x="{(w - legend) / 2}" y="18" text-anchor="middle" font-size="14">{scene}: '
             'mean abs error against memory per pixel and frame time (1e-7: exact)</text>']
    names = sorted({p["strategy"] for p in pts})
    palette = dict(zip(names, colours(len(names))))
    for k, (key, label, log) in enumerate([("bytes", "bytes per pixel (log)", True),
                                           ("ms", "ms per frame (log)", True)]):
        x0 = pad + k * (panel + gap)
        vals = [p[key] for p in pts]
        lo_x = math.log10(min(vals)) if log else 0.0
        hi_x = math.log10(max(vals)) if log else max(vals) * 1.05

        def xy(p):
            xv = math.log10(p[key]) if log else p[key]
            ev = math.log10(max(p["mean"], floor))
            return (x0 + panel * (xv - lo_x) / max(hi_x - lo_x, 1e-9),
                    h - pad - (h - 2 * pad) * (ev - lo_e) / max(hi_e - lo_e, 1e-9))

        parts += [f'<line x1="{x0}" y1="{h - pad}" x2="{x0 + panel}" y2="{h - pad}" '
                  'stroke="black"/>',
                  f'<line x1="{x0}" y1="{pad}" x2="{x0}" y2="{h - pad}" stroke="black"/>',
                  f'<text x="{x0 + panel / 2}" y="{h - 20}" text-anchor="middle">{label}</text>']
        for t in range(5):
            xv = lo_x + (hi_x - lo_x) * t / 4
            tick = 10 ** xv if log else xv
            parts.append(f'<text x="{x0 + panel * t / 4}" y="{h - pad + 14}" '
                         f'text-anchor="middle">{tick:.3g}</text>')
        for t in range(int(math.floor(lo_e)), int(math.ceil(hi_e)) + 1):
            y = h - pad - (h - 2 * pad) * (t - lo_e) / max(hi_e - lo_e, 1e-9)
            if pad <= y <= h - pad:
                parts.append(f'<text x="{x0 - 4}" y="{y + 4}" text-anchor="end">1e{t}</text>')
        for i, name in enumerate(names):
            colour = palette[name]
            series = [p for p in pts if p["strategy"] == name]
            # In the order of the parameter (numbers by value, words as swept), so that each
            # panel's line follows the sweep.
            swept = [p for p in series if p["option"]]
            sweep = sorted(swept, key=lambda p: (sweep_key(p["option"]), swept.index(p)))
            if len(sweep) > 1:
                line = " ".join(f"{x:.1f},{y:.1f}" for x, y in map(xy, sweep))
                parts.append(f'<polyline points="{line}" fill="none" stroke="{colour}"/>')
            for p in series:
                x, y = xy(p)
                parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3" fill="{colour}">'
                             f'<title>{name} {p["option"]}: {p["mean"]:.3g}, {p[key]:.3g}'
                             '</title></circle>')
            if k == 1:
                parts.append(f'<circle cx="{w - legend + 10}" cy="{pad + 14 * i - 4}" r="4" '
                             f'fill="{colour}"/><text x="{w - legend + 18}" y="{pad + 14 * i}" '
                             f'font-size="11">{name}</text>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def read_csv(path):
    """The points of a CSV this script wrote."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [dict(scene=r["scene"], strategy=r["strategy"], option=r["option"], **{"class": r["class"]},
                 mean=float(r["mean_abs"]), rmse=float(r["rmse"]), psnr=r["psnr"],
                 ms=float(r["ms"]), bytes=float(r["bytes_per_pixel"])) for r in rows]


def main():
    ap = run_arguments(SCENES)
    ap.add_argument("--csv", default="bench/results/tradeoff.csv")
    ap.add_argument("--svg-dir", default="bench/results")
    ap.add_argument("--from-csv", action="store_true",
                    help="plot the points of an earlier run's CSV instead of measuring")
    args = ap.parse_args()
    if args.from_csv:
        pts = read_csv(args.csv)
    else:
        pts = points(args)
        os.makedirs(os.path.dirname(args.csv) or ".", exist_ok=True)
        with open(args.csv, "w") as f:
            f.write("scene,strategy,option,class,mean_abs,rmse,psnr,ms,bytes_per_pixel\n")
            for p in pts:
                f.write(f"{p['scene']},{p['strategy']},{p['option']},{p['class']},"
                        f"{p['mean']:.4g},{p['rmse']:.4g},{p['psnr']},{p['ms']:.2f},"
                        f"{p['bytes']:.1f}\n")
    for scene in args.scenes:
        write_svg(scene, [p for p in pts if p["scene"] == scene],
                  os.path.join(args.svg_dir, f"tradeoff-{scene}.svg"))


if __name__ == "__main__":
    main()
