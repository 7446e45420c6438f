#!/usr/bin/env bash
# The full-system study's smoke sweep (experiments/sweeps/full_systems.yaml, first world and seed,
# the notebooks' smoke settings: 4 missions) run twice, locally with --jobs 1 and through
# `scx sweep --slurm` on a single-node Slurm started here (scripts/slurm-local.sh, needs root),
# then `scx report` of both: their tables and figure data (.dat) must be identical.
#   usage: scripts/slurm-full-systems-smoke.sh [OUT_DIR]     (after a build in build/)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
out=$(mkdir -p "${1:-/tmp/scx_full_systems_smoke}" && cd "${1:-/tmp/scx_full_systems_smoke}" && pwd)
scx="$repo/build/bin/scx"
selection=(--config experiments/sweeps/full_systems.yaml --worlds w0 --seeds 0
           --set mission.budget_s=10 --set mission.eval_period=5 --set world.generator.size=6,5)

trap 'bash scripts/slurm-local.sh stop "$out/cluster"' EXIT
started=$(date +%s)
"$scx" sweep "${selection[@]}" --jobs 1 --out "$out/local"
eval "$(bash scripts/slurm-local.sh start "$out/cluster")"
export SLURM_CONF
submitted=$("$scx" sweep "${selection[@]}" --out "$out/slurm" --slurm --cpus-per-task 1)
echo "$submitted"
job=$(sed -n 's/.*submitted job \([0-9]*\) .*/\1/p' <<< "$submitted")
[ -n "$job" ] || { echo "no job id" >&2; exit 1; }
for _ in $(seq 1800); do
  [ -z "$(squeue --noheader --array --jobs "$job")" ] && break
  sleep 1
done
"$scx" sweep --status "$out/slurm"
"$scx" report --in "$out/local" --out "$out/local_report"
"$scx" report --in "$out/slurm" --out "$out/slurm_report"
tables() { grep '^|' "$1/report.md"; }
diff <(tables "$out/local_report") <(tables "$out/slurm_report")
dats=0
for dat in "$out"/local_report/*.dat; do
  cmp "$dat" "$out/slurm_report/$(basename "$dat")"
  dats=$((dats + 1))
done
echo "slurm-full-systems-smoke: passed in $(( $(date +%s) - started )) s: the report's tables and $dats .dat file(s) are identical"
