#!/usr/bin/env bash
# Runs every study of the Sec. VI catalogue (experiments/results/README.md) at the checked-out
# commit, one sweep after the other, each with `scx sweep --jobs JOBS` into out/<study>; resumable
# (finished runs are skipped). The three studies on recorded completions share the recordings of
# fusion_strategies (identical runs: the same scenario, overrides and seed). Then, per study:
#   build/bin/notebook_<study> --in out/<study> --out experiments/results/<study>
#   (full_systems_paper_scale: build/bin/notebook_full_systems --in out/full_systems_paper_scale ...)
#   python3 experiments/results/catalogue.py
# Usage, from the repository root: bash experiments/run_catalogue.sh [JOBS] [SCX_BINARY]
set -euo pipefail
jobs=${1:-2}
scx=${2:-build/bin/scx}
worlds="--worlds w0,w1,w2"
sweep() {
  local name=$1
  shift
  "$scx" sweep --config "experiments/sweeps/$name.yaml" --jobs "$jobs" --out "out/$name" "$@"
}
share_recordings() {  # FROM TO
  mkdir -p "out/$2/runs"
  for d in out/"$1"/runs/*__record__*; do
    if [ -f "$d/complete.json" ] && [ ! -e "out/$2/runs/$(basename "$d")" ]; then cp -al "$d" "out/$2/runs/"; fi
  done
}
sweep full_systems
sweep fusion_strategies $worlds
share_recordings fusion_strategies confidence_threshold
share_recordings fusion_strategies map_types
sweep confidence_threshold $worlds
sweep map_types $worlds
sweep ablation $worlds
sweep planning_on_maps $worlds
sweep information_gains $worlds
sweep planner_budget
sweep full_systems_paper_scale
