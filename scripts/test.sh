#!/usr/bin/env bash
# Installs what is needed, builds everything (tests, benchmarks, CLI) and runs the whole test suite;
# then the hardening stages of issue 21: the suites that do not link LibTorch built with
# AddressSanitizer + UndefinedBehaviorSanitizer (clang, `cmake --preset asan`), halting on the first
# report, and a smoke run of every libFuzzer target (SCX_FUZZ_SECONDS each, scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2

echo "test.sh: sanitizer stage"
cmake --preset asan
cmake --build --preset asan
ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  ctest --test-dir build-asan -L '^(core|sim|maps|dynamics|planners)$' --output-on-failure -j2

echo "test.sh: fuzz smoke stage"
mkdir -p out/fuzz
for corpus in tests/fuzz/corpus/*/; do
  target=$(basename "$corpus")
  log=out/fuzz/$target.log
  if ! bash scripts/fuzz.sh "$target" "${SCX_FUZZ_SECONDS:-60}" > "$log" 2>&1; then
    tail -n 60 "$log"
    echo "test.sh: fuzz_$target found a crash, hang or leak (reproducer and log in out/fuzz/)" >&2
    exit 1
  fi
  echo "fuzz_$target: $(grep -E '^#[0-9]+ +DONE' "$log" | tail -n 1)"
done
