#!/usr/bin/env bash
# oitref against Mesa's llvmpipe, side by side in one run (bench/compare_llvmpipe.py): installs
# Mesa's EGL and OpenGL packages if missing (only this script needs them), builds the GL peer
# (bench/peers/llvmpipe) and oitref's side (bench/peer_workloads), then runs both alternately and
# prints the ratio table. Arguments go to compare_llvmpipe.py (--rounds, --frames, --threads,
# --scaling, --n, --only, --json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash bench/peers/llvmpipe/setup.sh oitref peer_workloads
exec python3 bench/compare_llvmpipe.py "$@"
