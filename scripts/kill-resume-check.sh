#!/usr/bin/env bash
# Kills a sweep with SIGKILL again and again and resumes it, then checks that nothing of it lies:
# every run complete, metrics.csv, trajectory.csv and motions.csv byte-identical to an uninterrupted
# sweep's, summary.json equal apart from its wall-time fields, `scx report`'s tables and figure data
# identical. Odd kills hit the whole process group, even ones the sweep process alone (its missions
# must die with it: none may be left running). The delays come from a seeded RNG and are recorded
# in OUT/kills.txt.
#   usage: scripts/kill-resume-check.sh [--scx build/bin/scx] [--seed 1] [--kills 20] [--out DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
scx=build/bin/scx seed=1 kills=20 out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --scx) scx=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --kills) kills=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "usage: kill-resume-check.sh [--scx PATH] [--seed N] [--kills N] [--out DIR]" >&2; exit 2 ;;
  esac
done
scx=$(realpath "$scx")
out=${out:-$(mktemp -d /tmp/scx_kill_resume.XXXXXX)}
mkdir -p "$out"
command -v jq >/dev/null || { echo "kill-resume-check: jq missing (scripts/install-deps.sh installs it)" >&2; exit 1; }

cat > "$out/room.yaml" <<'YAML'
world: {seed: 5, generator: {size: [4.5, 4.0], min_rooms: 1, max_rooms: 1}}
map: {measured: {kind: tsdf}, view: {kind: measured}}
predictor: {kind: oracle}
planner: {gain: {kind: exp}}
mission: {budget_s: 6, predict_rate: 0, eval_period: 2}
YAML
cat > "$out/sweep.yaml" <<'YAML'
name: kill_resume
scenarios: [room.yaml]
variants:
  measured: []
  hierarchical: ["map.view.kind=hierarchical"]
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]
report:
  title: kill and resume
  tables: [{kind: planning, baseline: room/measured}]
  figures: [{kind: curves, name: curves, metrics: [C, M]}]
YAML
sweep() { "$scx" sweep --config "$out/sweep.yaml" --jobs 2 --out "$1"; }

now_ms() { echo $(( $(date +%s%N) / 1000000 )); }
start=$(now_ms)
sweep "$out/reference" > "$out/reference.txt"
sweep_ms=$(( $(now_ms) - start ))
# Delays up to 1.2 times one run's wall time (20 runs, 2 at once): most kills land inside the first
# runs, some after they finished, so that the sweep advances slowly and every kill hits it running.
max_ms=$(( sweep_ms * 12 / 100 ))
echo "kill-resume-check: uninterrupted sweep took $sweep_ms ms; killing at delays in [200, $max_ms] ms, RNG seed $seed"

RANDOM=$seed
echo "# kill mode delay_s sweep_was_running finished_after orphans_left" > "$out/kills.txt"
for k in $(seq 1 "$kills"); do
  ms=$(( 200 + (RANDOM * 32768 + RANDOM) % (max_ms > 201 ? max_ms - 200 : 1) ))
  delay=$(printf '%d.%03d' $((ms / 1000)) $((ms % 1000)))
  mode=$([ $((k % 2)) -eq 1 ] && echo group || echo sweep)
  setsid "$scx" sweep --config "$out/sweep.yaml" --jobs 2 --out "$out/killed" > "$out/killed_$k.txt" 2>&1 &
  pid=$!
  sleep "$delay"
  state=$(ps -o stat= -p "$pid" 2>/dev/null || true)
  running=$([[ -n "$state" && "$state" != Z* ]] && echo yes || echo no)
  if [ "$mode" = group ]; then kill -KILL -- "-$pid" 2>/dev/null || true; else kill -KILL "$pid" 2>/dev/null || true; fi
  wait "$pid" 2>/dev/null || true
  # A mission outliving its sweep would go on writing into a run the next sweep starts again.
  orphans=0
  for _ in $(seq 50); do
    orphans=$(pgrep -g "$pid" | wc -l || true)
    [ "$orphans" -eq 0 ] && break
    sleep 0.1
  done
  finished=$(find "$out/killed/runs" -name complete.json 2>/dev/null | wc -l || true)  # no runs/ yet: find fails
  echo "$k $mode $delay $running $finished $orphans" >> "$out/kills.txt"
  [ "$orphans" -eq 0 ] || { echo "kill-resume-check: kill $k left $orphans process(es) of the sweep running" >&2; exit 1; }
done
sweep "$out/killed" > "$out/resumed.txt"
cat "$out/kills.txt"

failures=0
differ() { echo "kill-resume-check: $*" >&2; failures=$((failures + 1)); }
for run in "$out"/reference/runs/*/; do
  id=$(basename "$run")
  k="$out/killed/runs/$id"
  [ -f "$k/complete.json" ] || { differ "$id: not complete"; continue; }
  for f in metrics.csv trajectory.csv motions.csv; do cmp -s "$run/$f" "$k/$f" || differ "$id/$f differs"; done
  wallless='del(.wall_time_s, .speed_up, .stage_wall_time_s)'
  [ "$(jq -S "$wallless" "$run/summary.json")" = "$(jq -S "$wallless" "$k/summary.json")" ] || differ "$id/summary.json differs"
  for f in measured.map sc_layer.map sc_voxels.ply coverage.png quality.png; do
    [ -f "$k/$f" ] || differ "$id/$f missing"
  done
done
"$scx" report --in "$out/reference" --out "$out/reference_report" > /dev/null
"$scx" report --in "$out/killed" --out "$out/killed_report" > /dev/null
tables() { grep '^|' "$1"/*.md; }
[ "$(tables "$out/reference_report")" = "$(tables "$out/killed_report")" ] || differ "the report's tables differ"
for dat in "$out"/reference_report/*.dat; do
  cmp -s "$dat" "$out/killed_report/$(basename "$dat")" || differ "$(basename "$dat") differs"
done
runs=$(ls -d "$out"/reference/runs/*/ | wc -l)
hits=$(awk '$4 == "yes"' "$out/kills.txt" | wc -l)
if [ $failures -eq 0 ]; then
  echo "kill-resume-check: passed: $kills SIGKILLs (seed $seed; $hits of them hit the sweep running), $runs runs identical to the uninterrupted sweep; log in $out/kills.txt"
else
  echo "kill-resume-check: FAILED ($failures difference(s)); files in $out" >&2
  exit 1
fi
