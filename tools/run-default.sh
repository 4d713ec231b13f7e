#!/usr/bin/env bash
# The main job: set up, build, and render the default scene with every strategy into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
./build/app/oitref render --strategy all --out out/default "$@"
