#!/usr/bin/env python3
"""Error of every strategy against the ground truth on every catalogue scene, from the results
JSON of `oitref validate --json` (docs/results-schema.md), as the markdown tables of
docs/error-tables.md.

    python3 bench/error_tables.py [--oitref build/app/oitref] [--size 256] [--threads 2] \
        [--save DIR] > docs/error-tables.md
    python3 bench/error_tables.py --from DIR > docs/error-tables.md

The first form runs `oitref validate --json` per scene (and keeps the documents in DIR with
--save); the second makes the page again from documents kept before.

Each scene is validated at SIZE x SIZE (the recorded regression figures of
tests/reference/recorded_errors.h are at 128x128). Every registered strategy is listed, with
its default options."""
import datetime
import glob
import json
import os
import platform
import sys

from validate_table import rows_of, run_arguments, validate_doc

SCENES = ["planes", "planes:order=f2b", "cyclic-triangles", "intersecting", "three-objects",
          "three-objects:two_sided=true", "three-objects:teapot_material=checker", "half-moon",
          "three-meshes-pan", "wide", "deep", "deep-occluded", "particles", "particles:smoke_z=-1",
          "particles-approach", "particles-textured", "foliage", "engine", "atrium", "many-lights",
          "hairball"]
# Debian's glTF samples with textures (assimp-testmodels): ClearCoatTest's BLEND material takes
# its alpha from a texture; the others are opaque, textured through transforms and two sets.
GLTF = "/usr/share/assimp/models/glTF2/"
SCENES += [GLTF + "ClearCoat-glTF/ClearCoatTest.gltf",
           GLTF + "textureTransform/TextureTransformTest.gltf",
           GLTF + "BoxTextured-glTF/BoxTextured.gltf",
           GLTF + "BoxTexcoords-glTF/boxTexcoords.gltf"]


def options_prose(doc):
    """Each strategy's options in the run, as its results document records them (the registry's
    defaults unless the run set them): "`kbuffer` kbuffer-k 8, kbuffer-overflow tail-blend"."""
    parts = []
    for s in doc["strategies"]:
        if s.get("options"):
            parts.append(f"`{s['id']}` " + ", ".join(f"{k} {v}" for k, v in s["options"].items()))
    return "; ".join(parts)


def cpu():
    """The machine: its processor's model name and its CPU count."""
    model = platform.processor() or "unknown CPU"
    try:
        with open("/proc/cpuinfo") as f:
            model = next(l.split(":", 1)[1].strip() for l in f if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return f"{os.cpu_count()} CPUs, {model}"


def main():
    ap = run_arguments(SCENES)
    ap.add_argument("--save", help="keep each scene's results JSON in this folder")
    ap.add_argument("--from", dest="source", help="read the results JSON kept in this folder")
    args = ap.parse_args()
    docs = []
    if args.source:
        for path in sorted(glob.glob(os.path.join(args.source, "*.json"))):
            with open(path) as f:
                docs.append(json.load(f))
        order = {s: k for k, s in enumerate(SCENES)}
        docs.sort(key=lambda d: order.get(d["scene"]["spec"], len(order)))
    else:
        for k, scene in enumerate(args.scenes):
            docs.append(validate_doc(args.oitref, scene, args.size, args.threads))
            print(f"{scene}: done", file=sys.stderr)
            if args.save:
                os.makedirs(args.save, exist_ok=True)
                with open(os.path.join(args.save, f"{k:02d}.json"), "w") as f:
                    json.dump(docs[-1], f)
    if not docs:
        sys.exit("no results")
    first = docs[0]
    size, threads = first["scene"]["width"], first["options"]["threads"]
    build = first["build"]
    broken = [f"`{s['id']}` on `{d['scene']['spec']}`" for d in docs for s in d["strategies"]
              if s["result"] == "fail"]
    verdict = ("Every exact, exact-within-K and bounded strategy passes its class on every scene."
               if not broken else "These break their class: " + ", ".join(broken) + ".")
    print(f"""# Measured error of every strategy

Generated {datetime.date.today()} on {platform.node() or "this machine"} ({cpu()}), oitref
{build["version"]} ({build["build_type"]}, compiler {build["compiler"]}, {build["arch"] or "baseline"}),
with `python3 bench/error_tables.py > docs/error-tables.md`, which prints this whole page from
the results JSON of `oitref validate --json` (docs/results-schema.md). The regression figures the
tests hold every strategy to, at 128x128, are in `tests/reference/recorded_errors.h`. {verdict}
Error against memory and time, with each bounded-memory technique's size swept:
`bench/results/tradeoff.csv` and `tradeoff-*.svg` (`bench/tradeoff.py`). What narrower storage
formats add to a strategy's error: `docs/format-errors.md` (`bench/format_errors.py`). The first
row of a table (`opaque`) also pays the first touch of the frame's buffers.
""")
    print(f"Measured with `oitref validate` at {size}x{size}, {threads} threads. Columns: max abs "
          "error, mean abs error, RMSE, PSNR (dB), share of pixels with a channel off by more than 1/255, frame "
          "time (ms, one frame: compare within a table only), memory per pixel a GPU would need "
          "(Strategy::bytesPerPixel), mean SSIM of the luminance (Wang et al. 2004; 1 = the "
          "truth) and mean FLIP (Andersson et al. 2020, LDR; 0 = the truth), both on the sRGB "
          "display values. The strategies' options, as the results record them: "
          f"{options_prose(docs[0])}.\n")
    for doc in docs:
        rows = rows_of(doc)
        print(f"### {doc['scene']['spec']}\n")
        print("| strategy | max abs | mean abs | RMSE | PSNR | > 1/255 | ms | B/pixel | SSIM | "
              "FLIP | class |")
        print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |")
        for r in rows:
            print(f"| `{r['strategy']}` | {r['max']:.3g} | {r['mean']:.3g} | {r['rmse']:.3g} | "
                  f"{r['psnr']} | {r['over255']:.2f} % | {r['ms']:.1f} | {r['bytes']:.0f} | "
                  f"{'-' if r['ssim'] is None else format(r['ssim'], '.4f')} | "
                  f"{r['flip']:.4f} | {r['class']} {r['result']} |")
        print()
        sys.stdout.flush()


if __name__ == "__main__":
    main()
