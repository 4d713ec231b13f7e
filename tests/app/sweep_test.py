#!/usr/bin/env python3
"""`oitref sweep` on one machine, in shards under GNU parallel, and with a shard killed and run
again: the merged results must equal the single-machine run's (every key but the measured times)
and a plain `validate` over the same frames (every key but the command, the files and the times),
the images byte for byte; nothing may be lost or counted twice; bad manifests and shards exit 2.

    sweep_test.py OITREF SCHEMA WORK_DIR"""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import jsonschema

from sweep_compare import differences, same_sweep, strip

OITREF, SCHEMA, WORK = [os.path.abspath(a) for a in sys.argv[1:4]]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def run(args, expect=0):
    r = subprocess.run([OITREF] + args, capture_output=True, text=True)
    check(r.returncode == expect, f"oitref {' '.join(args)}: exit {r.returncode}, expected "
          f"{expect}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    return r


def untrusted_results(m, w):
    """A sweep's folder copied back from elsewhere may have been edited: a job's results naming
    a file outside the sweep, another job's strategies, or a FIFO in a job's place are refused
    with exit 2, before the merge writes anything (no results/ folder), and nothing of the files
    outside is read. The merged results name the jobs' images beside them only through the
    sweep's folder: a report of them alone needs --allow-path."""
    def edited(name, change):
        folder = w(name)
        shutil.copytree(w("single"), folder)
        shutil.rmtree(os.path.join(folder, "results"))
        job = sorted(glob.glob(os.path.join(folder, "jobs", "*.json")))[1]
        change(job)
        return folder

    def rewrite(job, edit):
        doc = json.load(open(job))
        edit(doc)
        with open(job, "w") as f:
            json.dump(doc, f)

    def outside_image(doc):
        doc["strategies"][0]["frames"][0]["files"]["image"] = "../../../../../../../etc/passwd"

    def strategy_twice(doc):
        doc["strategies"].append(doc["strategies"][0])

    def fifo(job):
        os.remove(job)
        os.mkfifo(job)

    for name, change, word in [
            ("outside-image", lambda job: rewrite(job, outside_image), "lies outside"),
            ("strategy-twice", lambda job: rewrite(job, strategy_twice), "lists the strategies"),
            ("fifo-results", fifo, "is a FIFO")]:
        folder = edited(name, change)
        start = time.monotonic()
        r = run(["sweep", "merge", m, "--out", folder], 2)
        check(word in r.stderr and r.stderr.count("\n") == 1 and
              not os.path.exists(os.path.join(folder, "results")) and
              time.monotonic() - start < 30,
              f"a merge of {name}: {r.stderr}")
    results = sorted(glob.glob(w("single/results/*.json")))
    r = run(["report"] + results + ["--out", w("alone.html")], 2)
    check("lies outside" in r.stderr and "--allow-path" in r.stderr, f"report alone: {r.stderr}")
    run(["report"] + results + ["--out", w("alone.html"), "--allow-path", w("single")])
    # A manifest's scene file must lie beside it.
    os.makedirs(w("nested/inner"))
    with open(w("nested/scene.json"), "w") as f:
        f.write(open(w("manifests/scene.json")).read())
    with open(w("nested/inner/m.json"), "w") as f:
        json.dump({"sweep": "up", "scenes": ["../scene.json"], "strategies": ["opaque"]}, f)
    r = run(["sweep", w("nested/inner/m.json"), "--out", w("up")], 2)
    check("lies outside" in r.stderr and not os.path.exists(w("up")), f"a scene above: {r.stderr}")
    run(["sweep", w("nested/inner/m.json"), "--out", w("up"), "--allow-path", w("nested")])


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    w = lambda name: os.path.join(WORK, name)
    manifest = {"sweep": "test", "scenes": ["three-meshes-pan", "planes:n=6"],
                "strategies": ["presort-lf", "wboit", "kbuffer"], "strategies_per_job": 2,
                "options": [[], ["--kbuffer-k", "4"]], "frames": 3, "width": 48, "height": 32,
                "threads": 1}
    with open(w("m.json"), "w") as f:
        json.dump(manifest, f)
    m = w("m.json")
    # 2 scenes x 2 option sets x (3 frames, 1 frame) x 2 groups of strategies.
    jobs = 2 * (3 + 1) * 2

    single = run(["sweep", m, "--out", w("single")])
    check(f"{jobs} jobs" in single.stdout, single.stdout)
    validator = jsonschema.Draft202012Validator(json.load(open(SCHEMA)))
    for f in sorted(glob.glob(w("single/results/*.json"))):
        errors = [e.message for e in validator.iter_errors(json.load(open(f)))]
        check(not errors, f"{f} breaks the results schema: {errors[:3]}")
    summary = json.load(open(w("single/sweep.json")))
    check(summary["jobs"] == jobs and len(summary["results"]) == 4, f"sweep.json: {summary}")

    # The merge of a scene's per-frame jobs is the validate run over those frames.
    run(["validate", "--quiet", "--scene", "three-meshes-pan", "--strategy",
         "presort-lf,wboit,kbuffer", "--frames", "3", "--threads", "1", "--width", "48",
         "--height", "32", "--kbuffer-k", "4", "--json", w("direct.json")])
    drop = ("command", "out", "files", "sweep")
    d = differences(strip(json.load(open(w("direct.json"))), drop),
                    strip(json.load(open(w("single/results/00-o1.json"))), drop))
    check(not d, f"the merged results are not the validate run's: {d[:8]}")

    # Three shards under GNU parallel, then the merge.
    r = subprocess.run(["parallel", "--will-cite", "-j2", OITREF, "sweep", m, "--shard", "{}/3",
                        "--out", w("parallel"), ":::", "1", "2", "3"], capture_output=True,
                       text=True)
    check(r.returncode == 0, f"GNU parallel: exit {r.returncode}: {r.stdout}{r.stderr}")
    run(["sweep", "merge", m, "--out", w("parallel")])
    same_sweep(w("single"), w("parallel"), "GNU parallel", check)

    # A shard killed in the middle: the merge names what is missing; the shard run again runs
    # only that, and the merge equals the single-machine run.
    killed = w("killed")
    p = subprocess.Popen([OITREF, "sweep", m, "--shard", "2/3", "--out", killed],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 60
    while time.time() < deadline and not glob.glob(os.path.join(killed, "jobs", "*.json")):
        time.sleep(0.02)
    os.kill(p.pid, signal.SIGKILL)
    p.wait()
    time.sleep(0.5)  # the job's child dies with it (PR_SET_PDEATHSIG)
    done_before = len(glob.glob(os.path.join(killed, "jobs", "*.json")))
    shard_jobs = len(range(1, jobs, 3))
    check(0 < done_before < shard_jobs, f"killed after {done_before} of {shard_jobs} jobs")
    for i in ("1", "3"):
        run(["sweep", m, "--shard", f"{i}/3", "--out", killed])
    merge = run(["sweep", "merge", m, "--out", killed], 2)
    check(f"{shard_jobs - done_before} of {jobs} jobs" in merge.stderr, merge.stderr)
    again = run(["sweep", m, "--shard", "2/3", "--out", killed])
    check(again.stdout.count("done before") == done_before, again.stdout)
    run(["sweep", "merge", m, "--out", killed])
    same_sweep(w("single"), killed, "a killed shard run again", check)
    merged_ids = [j for f in sorted(glob.glob(os.path.join(killed, "results", "*.json")))
                  for j in json.load(open(f))["sweep"]["jobs"]]
    check(len(merged_ids) == jobs and len(set(merged_ids)) == jobs,
          f"{len(merged_ids)} jobs merged ({len(set(merged_ids))} distinct), {jobs} expected")

    # Bad input: exit 2, naming the problem, before any job.
    bad = [("not JSON", "{", "malformed JSON"), ("an unknown key", '{"sweep":"x","scenes":["planes"],'
            '"colour":1}', "unknown key"), ("an unknown scene", '{"sweep":"x","scenes":["nope"]}',
            "nope"), ("a bad option", '{"sweep":"x","scenes":["planes"],"options":[["--peel-'
            'layers","-3"]]}', "peel-layers"), ("an unknown strategy", '{"sweep":"x","scenes":'
            '["planes"],"strategies":["fast"]}', "fast"), ("no name", '{"scenes":["planes"]}',
            "sweep")]
    bad += [("a scene twice", '{"sweep":"x","scenes":["planes","planes"]}', "twice"),
            ("no strategy", '{"sweep":"x","scenes":["planes"],"strategies":[]}', "no strategy"),
            ("a flag the sweep sets", '{"sweep":"x","scenes":["planes"],"options":[["--out",'
             '"elsewhere"]]}', "--out"),
            ("a flag the manifest sets", '{"sweep":"x","scenes":["planes"],"options":'
             '[["--width=9"]]}', "--width")]
    for name, text, word in bad:
        with open(w("bad.json"), "w") as f:
            f.write(text)
        r = run(["sweep", w("bad.json"), "--out", w("bad")], 2)
        check(word in r.stderr and not os.path.exists(w("bad")), f"{name}: {r.stderr}")
    for shard in ("0/3", "4/3", "a/3", "1/0", "2"):
        r = run(["sweep", m, "--shard", shard, "--out", w("bad")], 2)
        check("--shard" in r.stderr, f"--shard {shard}: {r.stderr}")
    other = dict(manifest, options=[["--kbuffer-k", "2"]])
    with open(w("other.json"), "w") as f:
        json.dump(other, f)
    for args in (["sweep", w("other.json")], ["sweep", "merge", w("other.json")],
                 ["sweep", w("other.json"), "--shard", "1/2"]):
        r = run(args + ["--out", w("single")], 2)
        check("another manifest" in r.stderr, f"{' '.join(args)} into another's folder: {r.stderr}")

    # Jobs of two builds are refused: a copy of the sweep with one job's build changed.
    shutil.copytree(w("single"), w("two-builds"))
    job = sorted(glob.glob(w("two-builds/jobs/*.json")))[3]
    doc = json.load(open(job))
    doc["build"]["build_id"] = "0" * 40
    with open(job, "w") as f:
        json.dump(doc, f)
    r = run(["sweep", "merge", m, "--out", w("two-builds")], 2)
    check("one build" in r.stderr, f"two builds: {r.stderr}")
    # A folder that is not a sweep's is refused; its files stay.
    os.makedirs(w("busy"))
    with open(w("busy/notes.txt"), "w") as f:
        f.write("mine")
    r = run(["sweep", m, "--out", w("busy")], 2)
    check("notes.txt" in r.stderr and os.listdir(w("busy")) == ["notes.txt"],
          f"a folder of other files: {r.stderr}")
    # A scene file beside the manifest, the sweep run from elsewhere; a strategy that fails
    # its class: its shards end well, the merge says 3.
    os.makedirs(w("manifests"))
    with open(w("manifests/scene.json"), "w") as f:
        f.write(open(os.path.join(os.path.dirname(__file__), "..", "..", "scenes",
                                  "cyclic-triangles.json")).read())
    with open(w("manifests/fails.json"), "w") as f:
        json.dump({"sweep": "fails", "scenes": ["scene.json"], "strategies": ["blend-unsorted"],
                   "options": [["--exact"]], "width": 32, "height": 24}, f)
    r = subprocess.run([OITREF, "sweep", "manifests/fails.json", "--shard", "1/1", "--out",
                        "fails"], capture_output=True, text=True, cwd=WORK)
    check(r.returncode == 0 and "1 job(s) with a strategy over its bound" in r.stdout,
          f"a shard with a failing strategy: exit {r.returncode}: {r.stdout}{r.stderr}")
    r = subprocess.run([OITREF, "sweep", "merge", os.path.abspath(w("manifests/fails.json")),
                        "--out", "fails"], capture_output=True, text=True, cwd=WORK)
    check(r.returncode == 3, f"the merge of a failing strategy: exit {r.returncode}: {r.stderr}")

    untrusted_results(m, w)

    for f in failures:
        print("FAIL:", f)
    print(f"{jobs} jobs swept on one machine, in 3 shards under GNU parallel, and with a shard "
          f"killed after {done_before} jobs; {len(failures)} failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
