#!/usr/bin/env python3
"""`oitref validate --json/--csv` against app/results.schema.json and against the table the same
run prints: every document validates (with Debian's python3-jsonschema), every printed figure is
the JSON's, every CSV row holds the JSON's values, the files it names exist, and the schema
refuses broken documents (so that it is not vacuous).

    results_test.py OITREF SCHEMA WORK_DIR"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import jsonschema

OITREF, SCHEMA, WORK = sys.argv[1:4]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(args, expect):
    argv = [OITREF] + args
    r = subprocess.run(argv, capture_output=True, text=True)
    check(r.returncode == expect, f"{' '.join(argv)}: exit {r.returncode}, expected {expect}\n"
          f"{r.stdout}{r.stderr}")
    return r


def value(v):
    """A JSON figure as a float: inf, -inf and nan are strings there."""
    return float(v) if isinstance(v, str) else v


def e3(v):
    return f"{value(v):.3e}"


def table_rows(stdout):
    """The main table's strategy and image rows, by their first column."""
    rows, header = {}, False
    for line in stdout.splitlines():
        if line.startswith("strategy ") and "result" in line:
            header = True
            continue
        if header and line.startswith("verdict by class:"):
            break
        if header and line and not line.startswith(" "):
            f = line.split()
            rows[f[0]] = f
    return rows


def check_table(doc, stdout, name):
    rows = table_rows(stdout)
    check(len(rows) == len(doc["strategies"]) + len(doc["images"]),
          f"{name}: {len(rows)} rows printed, {len(doc['strategies'])} strategies and "
          f"{len(doc['images'])} images in the JSON")
    for s in doc["strategies"]:
        f, fr = rows.get(s["id"]), s["frames"][0]
        if f is None:
            failures.append(f"{name}: no row for {s['id']}")
            continue
        err = fr["error"]
        psnr = value(err["psnr"])
        ssim = fr["ssim"]
        expected = [s["id"], s["class"], e3(err["max_abs"]), e3(err["mean_abs"]), e3(err["rmse"]),
                    "inf" if math.isinf(psnr) else f"{psnr:.2f}",
                    f"{100 * value(err['share_over_8bit']):.4g}",
                    "-" if s["tolerance_class"]["kind"] == "approximate"
                    else str(fr["verdict"]["over_bound"]),
                    f"{value(fr['ms']):.2f}", f"{value(fr['x_ref']):.2f}",
                    f"{value(fr['bytes_per_pixel']):.1f}",
                    "-" if ssim is None else f"{value(ssim['luminance']):.4f}",
                    f"{value(fr['flip']):.4f}",
                    {"pass": "pass", "fail": "FAIL", "reported": "reported"}[s["result"]]]
        check(f == expected, f"{name}: row {f} is not the JSON's {expected}")
    for i in doc["images"]:
        f, e = rows.get(i["name"]), i["error"]
        psnr = value(e["psnr"])
        expected = [i["name"], "image", e3(e["max_abs"]), e3(e["mean_abs"]), e3(e["rmse"]),
                    "inf" if math.isinf(psnr) else f"{psnr:.2f}",
                    f"{100 * value(e['share_over_8bit']):.4g}", str(e["pixels_over_tolerance"]),
                    "-", "-", "-", "-" if i["ssim"] is None else f"{value(i['ssim']['luminance']):.4f}",
                    f"{value(i['flip']):.4f}", "pass" if i["pass"] else "FAIL"]
        check(f == expected, f"{name}: image row {f} is not the JSON's {expected}")
    if doc["scene"]["frames"] > 1:
        lines = stdout.splitlines()
        start = next(k for k, l in enumerate(lines) if l.startswith("temporal stability"))
        for s in doc["strategies"]:
            row = next(l.split() for l in lines[start:] if l.startswith(s["id"] + " "))
            expected = [s["id"], e3(s["popping"]["max"]), e3(s["popping"]["mean"])] + \
                [e3(fr["error"]["mean_abs"]) for fr in s["frames"]]
            check(row == expected, f"{name}: temporal row {row} against {expected}")


def check_csv(doc, file, name):
    with open(file, newline="") as f:
        rows = list(csv.DictReader(f))
    expected = [("strategy", s, fr) for s in doc["strategies"] for fr in s["frames"]] + \
        [("image", i, i) for i in doc["images"]]
    check(len(rows) == len(expected), f"{name}: {len(rows)} CSV rows, {len(expected)} expected")
    for row, (kind, item, fr) in zip(rows, expected):
        def equal(text, v):
            if v is None:
                return text == ""
            f = float(text)
            return f == value(v) or (math.isnan(f) and math.isnan(value(v)))
        same = {"kind": row["kind"] == kind, "id": row["id"] == item.get("id", item.get("name")),
                "scene": row["scene"] == doc["scene"]["spec"],
                "frame": int(row["frame"]) == fr["frame"],
                "class": row["class"] == (item["class"] if kind == "strategy" else "image"),
                "flip": equal(row["flip"], fr["flip"])}
        for key in ("max_abs", "mean_abs", "rmse", "psnr", "share_over_8bit"):
            same[key] = equal(row[key], fr["error"][key])
        ssim = fr["ssim"] or {}
        for key, column in (("luminance", "ssim_luminance"), ("r", "ssim_r"), ("g", "ssim_g"),
                            ("b", "ssim_b")):
            same[column] = equal(row[column], ssim.get(key))
        if kind == "strategy":
            judged = item["tolerance_class"]["kind"] != "approximate"
            same.update({
                "ms": equal(row["ms"], fr["ms"]), "x_ref": equal(row["x_ref"], fr["x_ref"]),
                "bytes_per_pixel": equal(row["bytes_per_pixel"], fr["bytes_per_pixel"]),
                "strategy_buffer_bytes":
                    int(row["strategy_buffer_bytes"]) == fr["strategy_buffer_bytes"],
                "over_bound": row["over_bound"] == (str(fr["verdict"]["over_bound"]) if judged
                                                    else ""),
                "worst_ratio": equal(row["worst_ratio"], fr["verdict"]["worst_ratio"] if judged
                                     else None),
                "result": row["result"] == ("fail" if not fr["verdict"]["pass"] else
                                            "reported" if item["result"] == "reported" else
                                            "pass")})
        else:
            same["result"] = row["result"] == item["result"]
        wrong = [k for k, ok in same.items() if not ok]
        check(not wrong, f"{name}: CSV row {row} differs from the JSON in {wrong}")


def check_files(doc, folder, name):
    listed = [f for t in doc["truth"] for f in t["files"].values()]
    # No SSIM map where SSIM does not apply (under its 11-pixel window).
    small = min(doc["scene"]["width"], doc["scene"]["height"]) < 11
    roles = {"image", "exr", "error", "flip"} | (set() if small else {"ssim"})
    for s in doc["strategies"]:
        for fr in s["frames"]:
            listed += fr["files"].values()
            check(set(fr["files"]) == roles and (fr["ssim"] is None) == small,
                  f"{name}: {s['id']} frame {fr['frame']} files {fr['files']}, ssim {fr['ssim']}")
    for i in doc["images"]:
        listed += i["files"].values()
    check(len(listed) > 0, f"{name}: no files listed")
    for f in listed:
        check(os.path.isfile(os.path.join(folder, f)), f"{name}: {f} is listed but not in {folder}")


def main():
    schema = json.load(open(SCHEMA))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    w = lambda name: os.path.join(WORK, name)
    run(["render", "--scene", "three-objects", "--width", "48", "--height", "32",
         "--strategy", "presort-lf,wboit", "--out", w("renders"), "--quiet"], 0)
    run(["render", "--scene", "three-meshes-pan", "--width", "48", "--height", "32",
         "--strategy", "presort-lf", "--frames", "3", "--out", w("path-renders"), "--quiet"], 0)
    cases = [
        ("all strategies", ["--scene", "planes:n=6,width=40,height=32", "--strategy", "all",
                            "--threads", "2", "--out", w("all")], 0, w("all")),
        ("a camera path", ["--scene", "three-meshes-pan", "--width", "48", "--height", "32",
                           "--frames", "3", "--strategy", "presort-lf,wboit,kbuffer", "--out",
                           w("path")], 0, w("path")),
        ("a failing strategy", ["--scene", "planes:n=6,alpha=0.5,width=32,height=24,order=f2b",
                                "--strategy", "blend-unsorted,opaque", "--exact"], 3, None),
        ("images made elsewhere", ["--scene", "three-objects", "--image",
                                   w("renders/presort-lf.png"), "--image", w("renders/wboit.png"),
                                   "--out", w("images")], 3, w("images")),
        # From frame 1 on, with an image of frame 2 (which fails against frame 1's truth) and one
        # of frame 1; the JSON inside --out, which the run makes.
        ("a later frame", ["--scene", "three-meshes-pan", "--first-frame", "1", "--frames", "2",
                           "--strategy", "presort-lf,opaque", "--image",
                           w("path-renders/presort-lf.0001.png"), "--image",
                           w("path-renders/presort-lf.0002.png"), "--out", w("later")], 3,
         w("later")),
        ("an image under the SSIM window", ["--scene", "planes:n=4", "--width", "8", "--height",
                                            "8", "--strategy", "presort-lf,wboit", "--out",
                                            w("tiny")], 0, w("tiny")),
    ]
    docs = []
    files = []
    for k, (name, args, code, folder) in enumerate(cases):
        base = os.path.join(folder, "results") if folder else w(f"r{k}")
        files.append(base + ".json")
        args = ["validate"] + args + ["--json", base + ".json", "--csv", base + ".csv"]
        r = run(args, code)
        doc = json.load(open(base + ".json"))
        errors = [f"{'/'.join(map(str, e.path))}: {e.message}" for e in validator.iter_errors(doc)]
        check(not errors, f"{name}: the document breaks the schema: {errors[:5]}")
        check(doc["exit_code"] == code and doc["pass"] == (code == 0), f"{name}: exit in JSON")
        check(doc["command"] == [OITREF] + args, f"{name}: command {doc['command']}")
        check_table(doc, r.stdout, name)
        check_csv(doc, base + ".csv", name)
        if folder:
            check_files(doc, folder, name)
        docs.append(doc)
    check(len(docs[1]["truth"]) == 3 and all(len(s["frames"]) == 3 for s in docs[1]["strategies"]),
          "three frames of truth and of every strategy")
    failed = docs[2]["strategies"][0]
    check(failed["result"] == "fail" and "--debug-pixel" in failed["reproduce"],
          f"the failing strategy: {failed['result']} {failed['reproduce']!r}")
    check([c["class"] for c in docs[0]["classes"]][0] == "exact", "classes in class order")
    check(sum(c["strategies"] for c in docs[0]["classes"]) == len(docs[0]["strategies"]),
          "every strategy in a class")
    check([i["result"] for i in docs[3]["images"]] == ["pass", "fail"], "image verdicts")
    later = docs[4]
    check([t["frame"] for t in later["truth"]] == [1, 2] and
          [f["frame"] for f in later["strategies"][0]["frames"]] == [1, 2] and
          later["scene"]["first_frame"] == 1, "frames 1 and 2")
    check([(i["frame"], i["result"]) for i in later["images"]] == [(1, "pass"), (1, "fail")],
          f"the images against frame 1: {later['images']}")
    check("verdict by class: image: 1 of 2 pass;" in run(["validate"] + cases[4][1], 3).stdout,
          "the verdict line")

    # The report takes every one of them, and refuses broken documents naming the file.
    run(["report"] + files + ["--out", w("report.html")], 0)
    good = json.load(open(files[0]))
    breakages = {
        "not JSON": "{", "an array": "[]", "a version as a string":
            json.dumps(dict(good, schema_version="1")),
        "no frames": json.dumps(dict(good, strategies=[dict(good["strategies"][0], frames=[])])),
        "no scene": json.dumps({k: v for k, v in good.items() if k != "scene"}),
        "a word for a figure": json.dumps(dict(good, strategies=[dict(
            good["strategies"][0], frames=[dict(good["strategies"][0]["frames"][0], error=dict(
                good["strategies"][0]["frames"][0]["error"], max_abs="big"))])])),
        "a missing image": json.dumps(dict(good, strategies=[dict(
            good["strategies"][0], frames=[dict(good["strategies"][0]["frames"][0],
                                                files={"image": "nowhere.png"})])])),
        "no truth": json.dumps(dict(good, truth=[])),
        "a command as one word": json.dumps(dict(good, command="oitref validate")),
        "files as a list": json.dumps(dict(good, truth=[dict(good["truth"][0], files=[])])),
        "a negative count": json.dumps(dict(good, strategies=[dict(
            good["strategies"][0], frames=[dict(good["strategies"][0]["frames"][0], verdict=dict(
                good["strategies"][0]["frames"][0]["verdict"], over_bound=-1))])])),
        "an absurd width": json.dumps(dict(good, scene=dict(good["scene"], width=1e12))),
        # Files named inside a results file lie beside it (docs/security.md), and are PNGs.
        "an image outside its folder": json.dumps(dict(good, strategies=[dict(
            good["strategies"][0], frames=[dict(good["strategies"][0]["frames"][0],
                                                files={"image": "../../../../../../etc/passwd"})])])),
        "an out folder outside": json.dumps(dict(good, out="/etc")),
        "an image that is not a PNG": json.dumps(dict(good, strategies=[dict(
            good["strategies"][0], frames=[dict(good["strategies"][0]["frames"][0],
                                                files={"image": "results.csv"})])])),
        "a number beyond double": json.dumps(good).replace('"schema_version": 1', '"schema_version": 1e400'),
    }
    for what, text in breakages.items():
        broken = os.path.join(WORK, "all", "broken.json")
        with open(broken, "w") as f:
            f.write(text)
        r = run(["report", broken, "--out", w("broken.html")], 2)
        check("broken.json" in r.stderr and not os.path.exists(w("broken.html")),
              f"report of a document with {what}: {r.stderr}")
    r = run(["report", files[0], "--out", WORK], 2)
    check("--out" in r.stderr, f"report --out a folder: {r.stderr}")
    before = open(files[0]).read()
    r = run(["report", files[0], "--out", files[0]], 2)
    check("--out" in r.stderr and open(files[0]).read() == before, f"report --out its input: "
          f"{r.stderr}")

    # The schema is not vacuous: each of these breaks it.
    broken = []
    d = json.loads(json.dumps(docs[0])); del d["pass"]; broken.append(("no pass", d))
    d = json.loads(json.dumps(docs[0])); d["schema_version"] = 2; broken.append(("version 2", d))
    d = json.loads(json.dumps(docs[0])); d["strategies"][0]["frames"][0]["error"]["max_abs"] = "big"
    broken.append(("a word for a figure", d))
    d = json.loads(json.dumps(docs[0])); d["strategies"][0]["result"] = "ok"
    broken.append(("an unknown result", d))
    d = json.loads(json.dumps(docs[0])); d["strategies"][0]["frames"][0]["flip"] = 1.5
    broken.append(("FLIP over 1", d))
    d = json.loads(json.dumps(docs[0])); d["extra"] = 1; broken.append(("an unknown key", d))
    for name, d in broken:
        check(not validator.is_valid(d), f"the schema accepts a document with {name}")

    # A results file that cannot be written is refused before any work, and nothing is left.
    r = run(["validate", "--scene", "planes", "--json", w("missing/r.json")], 2)
    check("--json" in r.stderr and not os.path.exists(w("missing")), f"--json refused: {r.stderr}")
    r = run(["validate", "--scene", "planes", "--csv", WORK], 2)
    check("--csv" in r.stderr, f"--csv of a folder: {r.stderr}")
    r = run(["validate", "--scene", "planes", "--json", w("x.json"), "--csv", w("x.json")], 2)
    check("--json" in r.stderr and not os.path.exists(w("x.json")), f"the same file: {r.stderr}")
    r = run(["validate", "--scene", "planes", "--json", w("o"), "--out", w("o")], 2)
    check("--out" in r.stderr and not os.path.exists(w("o")), f"--json is --out: {r.stderr}")
    # "o2/" and "o2" are one folder.
    run(["validate", "--scene", "planes:n=2,width=16,height=16", "--strategy", "opaque", "--out",
         w("o2") + "/", "--json", w("o2/r.json")], 0)
    check(os.path.exists(w("o2/r.json")) and os.path.exists(w("o2/opaque.png")), "--out o2/")

    for f in failures:
        print("FAIL:", f)
    print(f"{len(cases)} validate runs checked against the schema, the table and the CSV; "
          f"{len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
