#!/usr/bin/env bash
# Runs one libFuzzer target of tests/fuzz for SECONDS, starting from its seed corpus
# tests/fuzz/corpus/TARGET/. What it finds goes to out/fuzz/TARGET/: crash-*, timeout-*, oom-*
# (each a reproducer: build-asan/bin/fuzz_TARGET FILE), and corpus/, the inputs it added.
# Exits non-zero on a finding. Needs `cmake --preset asan && cmake --build --preset asan`.
# FUZZ_SEED=N fixes libFuzzer's random seed (CI's runs use one, so that a finding there reproduces
# here); unset, each run draws its own.
#   [FUZZ_SEED=N] scripts/fuzz.sh TARGET SECONDS      TARGET: pcd mesh world_yaml scenario map_file recording model_file
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -ne 2 ]; then
  echo "usage: scripts/fuzz.sh TARGET SECONDS (targets: $(ls tests/fuzz/corpus | tr '\n' ' '))" >&2
  exit 2
fi
target=$1
seconds=$2
bin=build-asan/bin/fuzz_$target
if [ ! -x "$bin" ] || [ ! -d "tests/fuzz/corpus/$target" ]; then
  echo "fuzz.sh: no target '$target' ($bin and tests/fuzz/corpus/$target); build with" \
       "'cmake --preset asan && cmake --build --preset asan'" >&2
  exit 2
fi
out=out/fuzz/$target
mkdir -p "$out/corpus"
# A run of one input may take 10 s and 2 GB; the map-file seeds are a 32-kB block.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:allocator_may_return_null=0
export LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan_suppressions.txt
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
exec "$bin" -seed="${FUZZ_SEED:-0}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -artifact_prefix="$out/" -print_final_stats=1 "$out/corpus" "tests/fuzz/corpus/$target"
