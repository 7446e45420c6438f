#!/usr/bin/env bash
# The main job: installs what is needed, builds, and runs an SC-Explorer mission (the paper's full
# system, experiments/configs/sc_explorer.yaml) in the default generated apartment with the shipped
# network. Results (metrics, summary, plots, maps) go to ${1:-out/main}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
out="${1:-out/main}"
./build/bin/scx world --seed 0 --out "$out/world"
./build/bin/scx explore --config experiments/configs/sc_explorer.yaml --force --out "$out/mission"
echo "main job: world in $out/world, mission results in $out/mission (summary.json, metrics.csv, coverage.png)"
