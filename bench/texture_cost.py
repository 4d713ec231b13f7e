#!/usr/bin/env python3
"""What quads and texture sampling cost each strategy: every strategy renders a textured
catalogue scene and the same scene with its textures taken out (the materials keep their
factors; the alpha-tested leaves become opaque cards; a constant alpha becomes the same value
per fragment, so that both interpolate every fragment's inputs), alternately, REPEAT times each, in one run on one machine; prints the median tile-stage time (`ms.tiles` of the
stats JSON: the fragment stage and the resolve, where shading runs) of each and the ratio.

    python3 bench/texture_cost.py BUILD/app/oitref [--scene particles-textured] [--repeat 5]
        [--threads 1] [--size 1024] [--csv FILE]

The untextured copy is written to a temporary folder (the scenes it is meant for use generators
only); it is a different image, so the ratio is the cost of the texture path, not of a
technique."""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "..", "scenes")


def untextured(scene, folder):
    with open(os.path.join(SCENES, scene + ".json")) as f:
        doc = json.load(f)
    for m in doc.get("materials", {}).values():
        removed = [m.pop(k, None) for k in
                   ("base_color_texture", "emissive_texture", "metallic_roughness_texture")]
        if not any(removed):
            continue
        if m.get("alpha_mode") == "mask":
            m.pop("alpha_mode")
            m.pop("alpha_cutoff", None)
        # A per-fragment alpha of the same value (a box around everything), so that the copy
        # still interpolates its fragments' inputs as a textured material does: the ratio is
        # the quads' coordinates and the sampling, not the uniform-triangle fast path.
        if not isinstance(m.get("alpha"), dict):
            m["alpha"] = {"kind": "box", "min": [-1e30] * 3, "max": [1e30] * 3,
                          "inside_alpha": m.get("alpha", 1)}
    path = os.path.join(folder, scene + "-untextured.json")
    with open(path, "w") as f:
        json.dump(doc, f)
    return path


def tiles_ms(oitref, scene, strategy, args, out):
    r = subprocess.run([oitref, "render", "--scene", scene, "--strategy", strategy, "--threads",
                        str(args.threads), "--width", str(args.size), "--height", str(args.size),
                        "--quiet", "--out", out], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{scene} {strategy}: {r.stderr}")
    name = strategy.replace("*", "-star")
    with open(os.path.join(out, name + ".json")) as f:
        return json.load(f)["ms"]["tiles"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("oitref")
    ap.add_argument("--scene", default="particles-textured")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--size", type=int, default=1024)
    ap.add_argument("--strategies", default="")
    ap.add_argument("--csv")
    args = ap.parse_args()
    listing = subprocess.run([args.oitref, "list", "--json"], capture_output=True, text=True)
    strategies = (args.strategies.split(",") if args.strategies else
                  [s["id"] for s in json.loads(listing.stdout)["strategies"]])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        plain = untextured(args.scene, tmp)
        for s in strategies:
            a, b = [], []
            for _ in range(args.repeat):
                b.append(tiles_ms(args.oitref, args.scene, s, args, os.path.join(tmp, "t")))
                a.append(tiles_ms(args.oitref, plain, s, args, os.path.join(tmp, "u")))
            ma, mb = statistics.median(a), statistics.median(b)
            rows.append((s, ma, mb, mb / ma))
            print(f"| {s} | {ma:.1f} | {mb:.1f} | {mb / ma:.2f} |", flush=True)
    if args.csv:
        with open(args.csv, "w") as f:
            f.write("strategy,untextured_ms,textured_ms,ratio\n")
            for r in rows:
                f.write(f"{r[0]},{r[1]:.3f},{r[2]:.3f},{r[3]:.4f}\n")


if __name__ == "__main__":
    main()
