"""Running `oitref validate` and reading its table: one row per strategy, with the columns the
command prints (app/validate_command.cpp), for the scripts that tabulate or plot them."""
import subprocess
import sys

CLASSES = ("exact", "bounded", "approximate")


def validate(oitref, scene, size, threads, strategy="all", extra=()):
    """The strategies' rows of `oitref validate` on `scene` at size x size, in table order."""
    cmd = [oitref, "validate", "--scene", scene, "--width", str(size), "--height", str(size),
           "--threads", str(threads), "--strategy", strategy] + list(extra)
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode not in (0, 3):
        sys.exit(f"{' '.join(cmd)} failed: {out.stderr}")
    rows = []
    for line in out.stdout.splitlines():
        f = line.split()
        if len(f) >= 12 and (f[1] in CLASSES or f[1].startswith("exact<=")):
            rows.append({"strategy": f[0], "class": f[1], "max": float(f[2]),
                         "mean": float(f[3]), "rmse": float(f[4]), "psnr": f[5],
                         "over255": float(f[6]), "ms": float(f[8]), "bytes": float(f[10]),
                         "result": f[11]})
    return rows
