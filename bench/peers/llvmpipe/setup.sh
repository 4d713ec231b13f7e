#!/usr/bin/env bash
# What the llvmpipe peer's scripts need before they run: Mesa's EGL and OpenGL packages (only
# the peer needs them) and oitref's own, the peer built in build/peer-llvmpipe, and oitref's
# targets named as arguments built in build/. Run from the repository root.
set -euo pipefail
bash tools/install-deps.sh libegl-dev libopengl-dev libgl1-mesa-dri libegl-mesa0 mesa-common-dev \
  libopenexr-dev cmake g++ make
bash tools/install-deps.sh
cmake -S bench/peers/llvmpipe -B build/peer-llvmpipe -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/peer-llvmpipe -j"$(nproc)"
if [[ ! -f build/CMakeCache.txt ]]; then cmake -S . -B build -DCMAKE_BUILD_TYPE=Release; fi
cmake --build build -j"$(nproc)" --target "$@"
