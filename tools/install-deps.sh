#!/usr/bin/env bash
# Installs the Debian packages oitref builds and tests with, and only those missing; with
# arguments, those packages instead (bench/compare_llvmpipe.sh's OpenGL packages).
# Idempotent: a second run installs nothing and does not touch the network.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libembree-dev libglm-dev libopenimageio-dev openimageio-tools libopenexr-dev
  libtbb-dev libassimp-dev assimp-testmodels nlohmann-json3-dev libcli11-dev
  libgtest-dev libbenchmark-dev libhwy-dev
  clang libclang-rt-14-dev  # the AddressSanitizer + UBSan build (tools/run-asan.sh)
)
if (($# > 0)); then packages=("$@"); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
