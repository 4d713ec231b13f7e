"""Running `oitref validate` and reading its results document (`--json`, docs/results-schema.md):
one row per strategy, with the figures of its main table (frame 0), for the scripts that
tabulate or plot them."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

SCHEMA_VERSION = 1  # the results schema these scripts read


def figure(v):
    """A results figure as a float (inf, -inf and nan are strings in the JSON)."""
    return float(v)


def rows_of(doc):
    """The strategies' rows of a results document, in table order."""
    if doc.get("schema") != "oitref-results" or doc.get("schema_version") != SCHEMA_VERSION:
        sys.exit(f"not an oitref results document of schema version {SCHEMA_VERSION}")
    rows = []
    for s in doc["strategies"]:
        f = s["frames"][0]
        e = f["error"]
        psnr = figure(e["psnr"])
        rows.append({"strategy": s["id"], "class": s["class"], "max": figure(e["max_abs"]),
                     "mean": figure(e["mean_abs"]), "rmse": figure(e["rmse"]),
                     "psnr": "inf" if psnr == float("inf") else f"{psnr:.2f}",
                     "over255": 100 * figure(e["share_over_8bit"]), "ms": figure(f["ms"]),
                     "bytes": figure(f["bytes_per_pixel"]),
                     "ssim": None if f["ssim"] is None else figure(f["ssim"]["luminance"]),
                     "flip": figure(f["flip"]), "result": s["result"]})
    return rows


def run_arguments(scenes):
    """The argument parser of the scripts that validate scenes: --oitref, --size, --threads and
    --scenes (default `scenes`)."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--oitref", default="build/app/oitref")
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--scenes", nargs="*", default=scenes)
    return ap


def validate_doc(oitref, scene, size, threads, strategy="all", extra=()):
    """The results document of `oitref validate` on `scene` at size x size."""
    with tempfile.TemporaryDirectory() as tmp:
        results = os.path.join(tmp, "results.json")
        cmd = [oitref, "validate", "--scene", scene, "--width", str(size), "--height", str(size),
               "--threads", str(threads), "--strategy", strategy, "--json", results] + list(extra)
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode not in (0, 3):
            sys.exit(f"{' '.join(cmd)} failed: {out.stderr}")
        with open(results) as f:
            return json.load(f)


def validate(oitref, scene, size, threads, strategy="all", extra=()):
    """The strategies' rows of `oitref validate` on `scene` at size x size, in table order."""
    return rows_of(validate_doc(oitref, scene, size, threads, strategy, extra))
