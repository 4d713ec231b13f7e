#!/usr/bin/env bash
# The A-buffer planes matrix of bench/RESULTS.md, measured so that thread scaling can be read on
# a shared VM whose two vCPUs need not run at the same speed:
#   1. every planes benchmark on 1 thread, pinned to CPU 0;
#   2. the same on 2 threads, unpinned;
#   3. planes-16 back to front on 1 thread pinned to each CPU in turn (presort-lf and
#      blend-unsorted), which says how fast each vCPU was during the run.
# Writes OUTDIR/planes.json (all runs, medians of 3) and prints RESULTS.md's tables.
# usage: bench/abuffer_planes.sh [OUTDIR]    (after tools/build.sh or a Release build in build/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-bench/out}
mkdir -p "$out"
bench=build/bench/abuffer_bench
variants='(0|1|2|4|8|9)'
run() {  # run JSON FILTER [taskset CPU]
    local json=$1 filter=$2 pin=${3:-}
    ${pin:+taskset -c "$pin"} "$bench" --benchmark_filter="$filter" --benchmark_repetitions=3 \
        --benchmark_report_aggregates_only=true --benchmark_min_time=0.1 \
        --benchmark_out_format=json --benchmark_out="$json" >/dev/null
}
run "$out/planes-1.json" "BM_ABufferPlanes/variant:$variants/.*/threads:1" 0
run "$out/planes-2.json" "BM_ABufferPlanes/variant:$variants/.*/threads:2"
for cpu in 0 1; do
    run "$out/cpu-$cpu.json" "BM_ABufferPlanes/variant:(2|8)/n:16/order:0/threads:1" "$cpu"
done
python3 - "$out" <<'EOF'
import json, sys
out = sys.argv[1]
merged = None
for part in ("planes-1", "planes-2"):
    with open(f"{out}/{part}.json") as f:
        data = json.load(f)
    if merged is None:
        merged = data
    else:
        merged["benchmarks"] += data["benchmarks"]
with open(f"{out}/planes.json", "w") as f:
    json.dump(merged, f)
print("| CPU | presort-lf ms | blend-unsorted ms |\n| --- | --- | --- |")
for cpu in (0, 1):
    with open(f"{out}/cpu-{cpu}.json") as f:
        ms = {b["run_name"].split("/")[1]: b["real_time"] for b in json.load(f)["benchmarks"]
              if b.get("aggregate_name") == "median"}
    print(f"| {cpu} | {ms['variant:2']:.1f} | {ms['variant:8']:.1f} |")
EOF
bench/abuffer_report.py "$out/planes.json"
