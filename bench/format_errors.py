#!/usr/bin/env python3
"""What a technique's storage formats cost, apart from the algorithm's own error: each strategy
that takes target formats, validated on every scene of bench/error_tables.py with its float32
targets and with narrower ones, as the markdown tables of docs/format-errors.md.

    python3 bench/format_errors.py [--oitref build/app/oitref] [--size 256] [--threads 2] \
        > docs/format-errors.md

Both runs of a row are judged against the same ground truth; the difference between them is the
storage's."""
import datetime
import platform
import sys

from error_tables import SCENES, cpu
from validate_table import rows_of, run_arguments, validate_doc

# (name, strategies, options of the narrower run): McGuire & Bavoil 2013's WBOIT targets, and
# depth peeling's depth buffers in the fixed-point formats GPUs offer.
VARIANTS = [
    ("WBOIT in RGBA16F and R8", "wboit,wboit-prepass",
     ["--wboit-accum-format", "rgba16f", "--wboit-reveal-format", "r8"]),
    ("Depth peeling in D24", "peel", ["--depth-format", "d24"]),
    ("Depth peeling in D16", "peel", ["--depth-format", "d16"]),
]


def main():
    ap = run_arguments(SCENES)
    args = ap.parse_args()
    print(f"""# What the storage formats cost

Generated {datetime.date.today()} on {platform.node() or "this machine"} ({cpu()}) with
`python3 bench/format_errors.py > docs/format-errors.md`, at {args.size}x{args.size},
{args.threads} threads: each strategy validated against the ground truth with its default
float32 targets and with the formats named (shading/formats.h; docs/pipeline.md "Samples and
storage formats"), so that the storage's error shows beside the algorithm's. Columns: max abs
error, mean abs error, share of pixels with a channel off by more than 1/255, memory per pixel
a GPU would need; float32 first, then the formats.
""")
    for name, strategies, options in VARIANTS:
        print(f"## {name}\n\n`{' '.join(options)}`\n")
        print("| scene | strategy | max abs | mean abs | > 1/255 | B/pixel | max abs | mean abs | "
              "> 1/255 | B/pixel |")
        print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for scene in args.scenes:
            base = rows_of(validate_doc(args.oitref, scene, args.size, args.threads, strategies))
            narrow = rows_of(validate_doc(args.oitref, scene, args.size, args.threads, strategies,
                                          options))
            for b, n in zip(base, narrow):
                print(f"| `{scene.rsplit('/', 1)[-1]}` | `{b['strategy']}` | {b['max']:.3g} | "
                      f"{b['mean']:.3g} | {b['over255']:.2f} % | {b['bytes']:.0f} | "
                      f"{n['max']:.3g} | {n['mean']:.3g} | {n['over255']:.2f} % | "
                      f"{n['bytes']:.0f} |")
            print(f"{scene}: done", file=sys.stderr)
            sys.stdout.flush()
        print()


if __name__ == "__main__":
    main()
