#!/usr/bin/env bash
# The main job: installs what is needed, builds, and runs it. Results go to ${1:-out/main}.
# Until missions land, the main job generates the default world and renders the view from its start.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
out="${1:-out/main}"
./build/bin/scx world --seed 0 --out "$out/world"
./build/bin/scx render --world seed:0 --width 640 --height 480 --out "$out/start_view"
echo "main job: results in $out"
