#!/usr/bin/env bash
# ctest readme_tour: runs every command of the README's "A short tour of the CLI" as written, in a
# fresh directory holding the files the tour names (my_scenario.yaml and my_world.yaml: the README's
# declarative world; chair.obj; map.pcd). Missions and sweeps get short limits appended
# (`--set mission.budget_s=10`, for sweeps also `--worlds w0 --seeds 0` where they choose none), notebooks `--smoke`;
# `build/bin/` becomes the build's bin folder. Fails at the first command that fails, and when the
# README links a file outside the repository.
#   usage: readme_tour.sh BUILD_BIN_DIR
set -euo pipefail
bin=$(realpath "${1:?usage: readme_tour.sh BUILD_BIN_DIR}")
repo=$(cd "$(dirname "$0")/.." && pwd)
readme="$repo/README.md"
tmp=$(mktemp -d /tmp/scx_readme_tour.XXXXXX)
trap 'rc=$?; [ $rc -ne 0 ] || rm -rf "$tmp"; exit $rc' EXIT
fail() { echo "readme_tour: $*" >&2; exit 1; }

# Markdown links leaving the repository: a newcomer's checkout has nothing there.
if grep -nE '\]\(\.\./|`\.\./[^`]*`' "$readme"; then fail "README.md links files outside the repository (above)"; fi

# The declarative world of the README's "Worlds" section, with the files it names.
awk '/^      units: m/{on=1} on{print substr($0, 7)} on && /^      start:/{exit}' "$readme" > "$tmp/my_scenario.yaml"
grep -q '^start:' "$tmp/my_scenario.yaml" || fail "README.md: no declarative world (units: m ... start:) found"
cp "$tmp/my_scenario.yaml" "$tmp/my_world.yaml"
cat > "$tmp/chair.obj" <<'OBJ'
v 0 0 0
v 0.5 0 0
v 0.5 0.5 0
v 0 0.5 0
v 0 0 0.9
v 0.5 0 0.9
v 0.5 0.5 0.9
v 0 0.5 0.9
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
OBJ
# A pillar of points, 0.1 m apart, in the second room.
awk 'BEGIN {
  n = 0
  for (k = 0; k <= 24; ++k) for (i = 0; i < 3; ++i) for (j = 0; j < 3; ++j) p[n++] = sprintf("%.1f %.1f %.1f", 6.5 + 0.1 * i, 1.5 + 0.1 * j, 0.1 * k)
  printf "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
  printf "WIDTH %d\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA ascii\n", n, n
  for (i = 0; i < n; ++i) print p[i]
}' > "$tmp/map.pcd"

# The tour's commands: its code block, continuation lines joined, comments dropped.
mapfile -t commands < <(awk '
  /^## A short tour of the CLI/{on=1; next}
  on && /^## /{exit}
  on && /^    [^ #]/ || (on && cont) {
    line = $0; sub(/^ +/, "", line); sub(/ +# .*$/, "", line)
    cont = sub(/ *\\$/, " ", line)
    cmd = cmd line
    if (!cont) { print cmd; cmd = "" }
  }' "$readme")
[ ${#commands[@]} -ge 10 ] || fail "README.md: found only ${#commands[@]} tour commands"

cd "$tmp"
n=0
for cmd in "${commands[@]}"; do
  run=${cmd//build\/bin\//$bin/}
  case "$cmd" in
    *" explore "*) run+=" --set mission.budget_s=10" ;;
    *" sweep "*--worlds*) run+=" --set mission.budget_s=10" ;;
    *" sweep "*) run+=" --set mission.budget_s=10 --worlds w0 --seeds 0" ;;
    */notebook_*) run+=" --smoke" ;;
  esac
  n=$((n + 1))
  echo "readme_tour: [$n/${#commands[@]}] $run"
  start=$(date +%s)
  if ! bash -c "$run" > "$tmp/cmd_$n.log" 2>&1; then
    tail -n 20 "$tmp/cmd_$n.log" >&2
    fail "README command failed: $cmd"
  fi
  echo "readme_tour:   ok ($(($(date +%s) - start)) s)"
done
echo "readme_tour: all ${#commands[@]} commands of the tour ran"
