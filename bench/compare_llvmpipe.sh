#!/usr/bin/env bash
# oitref against Mesa's llvmpipe, side by side in one run (bench/compare_llvmpipe.py): installs
# Mesa's EGL and OpenGL packages if missing (only this script needs them), builds the GL peer
# (bench/peers/llvmpipe) and oitref's side (bench/peer_workloads), then runs both alternately and
# prints the ratio table. Arguments go to compare_llvmpipe.py (--rounds, --frames, --threads,
# --scaling, --n, --only, --json).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0 mesa-common-dev \
  libopenexr-dev cmake g++ make
bash tools/install-deps.sh
cmake -S bench/peers/llvmpipe -B build/peer-llvmpipe -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/peer-llvmpipe -j"$(nproc)"
if [[ ! -f build/CMakeCache.txt ]]; then cmake -S . -B build -DCMAKE_BUILD_TYPE=Release; fi
cmake --build build -j"$(nproc)" --target oitref peer_workloads
exec python3 bench/compare_llvmpipe.py "$@"
