#!/usr/bin/env bash
# ctest slurm_sweep: a smoke sweep of 4 short runs through `scx sweep --slurm` on a single-node
# Slurm started here (scripts/slurm-local.sh) and stopped at the end, also on failure. Checks that
# every run's metrics.csv equals that of the same sweep run locally with --jobs 1, that --status
# counts 4 finished, that a task cancelled while it runs (scancel: SIGTERM) leaves its run
# unfinished, and that submitting again submits that task alone and completes the sweep.
#   usage: slurm_sweep.sh PATH/TO/scx
set -euo pipefail
scx=$(realpath "${1:?usage: slurm_sweep.sh PATH/TO/scx}")
repo=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d /tmp/scx_slurm_test.XXXXXX)
cluster="$tmp/cluster"
started=$(date +%s)

finish() {
  local rc=$?
  if [ $rc -ne 0 ]; then
    echo "slurm_sweep: FAILED; the daemons' logs and the tasks' output:" >&2
    for f in "$cluster"/slurmctld.log "$cluster"/slurmd.log "$tmp"/slurm/slurm/*.log; do
      [ -f "$f" ] && { echo "----- $f" >&2; tail -n 30 "$f" >&2; }
    done
  fi
  bash "$repo/scripts/slurm-local.sh" stop "$cluster" || true
  [ $rc -ne 0 ] || rm -rf "$tmp"
  exit $rc
}
trap finish EXIT

fail() { echo "slurm_sweep: $*" >&2; exit 1; }

# Waits until Slurm lists no task of job $1 (bounded).
wait_job() {
  for _ in $(seq 600); do
    [ -z "$(squeue --noheader --array --jobs "$1" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  fail "job $1 still listed after 120 s: $(squeue --array --jobs "$1" 2>&1)"
}

cat > "$tmp/room.yaml" <<'YAML'
world: {seed: 5, generator: {size: [4.5, 4.0], min_rooms: 1, max_rooms: 1}}
map: {measured: {kind: tsdf}, view: {kind: measured}}
predictor: {kind: oracle}
planner: {gain: {kind: exp}}
mission: {budget_s: 30, predict_rate: 0, eval_period: 10}
YAML
cat > "$tmp/sweep.yaml" <<'YAML'
name: slurm_smoke
scenarios: [room.yaml]
seeds: [0, 1, 2, 3]
YAML

"$scx" sweep --config "$tmp/sweep.yaml" --jobs 1 --out "$tmp/local" > "$tmp/local.txt"

eval "$(bash "$repo/scripts/slurm-local.sh" start "$cluster")"
export SLURM_CONF

# The job does not depend on the submitter's working directory: submit from elsewhere, relative paths.
cd "$tmp"
submit() { "$scx" sweep --config sweep.yaml --out slurm --slurm --cpus-per-task 1 --time 00:05:00; }
out=$(submit)
echo "$out"
job=$(sed -n 's/.*submitted job \([0-9]*\) (tasks \([0-9,-]*\) of 4).*/\1/p' <<< "$out")
[ -n "$job" ] || fail "no job id in: $out"
grep -q "(tasks 0,1,2,3 of 4)" <<< "$out" || fail "expected tasks 0,1,2,3 of 4: $out"
status=$("$scx" sweep --status slurm)
grep -q "squeue: ${job}_" <<< "$status" || fail "--status shows no squeue line of job $job: $status"

# Cancel task 0 while its mission flies.
run0=slurm/runs/room__base__default__seed0
for _ in $(seq 600); do [ -f "$run0/explore.log" ] && break; sleep 0.1; done
[ -f "$run0/explore.log" ] || fail "task 0 never started its run"
scancel "${job}_0"
wait_job "$job"
[ ! -f "$run0/complete.json" ] || fail "the cancelled run finished before scancel reached it (missions too short?)"
status=$("$scx" sweep --status slurm)
echo "$status"
grep -q "4 runs: 3 finished, 0 failed, 0 running, 1 missing" <<< "$status" || fail "unexpected status after scancel"

# Submitting again submits the cancelled task alone.
out=$(submit)
echo "$out"
grep -q "(tasks 0 of 4)" <<< "$out" || fail "the resubmission should hold task 0 alone: $out"
job2=$(sed -n 's/.*submitted job \([0-9]*\) .*/\1/p' <<< "$out")
wait_job "$job2"
status=$("$scx" sweep --status slurm)
echo "$status"
grep -q "4 runs: 4 finished, 0 failed, 0 running, 0 missing" <<< "$status" || fail "not all runs finished"
out=$(submit)
grep -q "nothing to submit" <<< "$out" || fail "a finished sweep submitted again: $out"

for k in 0 1 2 3; do
  id=room__base__default__seed$k
  cmp "local/runs/$id/metrics.csv" "slurm/runs/$id/metrics.csv" || fail "$id: metrics.csv differs from the local sweep's"
done
echo "slurm_sweep: passed in $(( $(date +%s) - started )) s"
