#!/usr/bin/env bash
# Installs what is needed, builds everything (tests, benchmarks, CLI) and runs the whole test suite,
# then the hardening stages (SCX_HARDENING=0 skips them): the LibTorch-free test suites
# under AddressSanitizer + UndefinedBehaviorSanitizer (`cmake --preset asan`, build-asan/), and
# every libFuzzer target of tests/fuzz for FUZZ_SECONDS each (default 60) from its seed corpus with
# libFuzzer's seed FUZZ_SEED (default 1, so that a finding reproduces; scripts/fuzz.sh). Any
# sanitizer report or fuzz finding fails the run. Each stage prints its wall time.
#   [SCX_HARDENING=0] [FUZZ_SECONDS=N] [FUZZ_SEED=N] bash scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds=${FUZZ_SECONDS:-60}
export FUZZ_SEED=${FUZZ_SEED:-1}

stage() {  # stage NAME COMMAND...: runs COMMAND, then prints how long it took
  local name=$1 start=$SECONDS
  shift
  echo "test.sh: stage '$name'"
  "$@"
  echo "test.sh: stage '$name' took $((SECONDS - start)) s"
}

build_release() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j2
}

# The sanitizer suites: the test folders that do not link LibTorch (CMake target sanitizer_tests).
sanitizer_suite() {
  cmake --preset asan
  cmake --build --preset asan
  ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 \
  LSAN_OPTIONS=suppressions=$PWD/tests/fuzz/lsan_suppressions.txt \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j2 -L '^(core|sim|maps|dynamics|planners)$'
}

fuzz_smoke() {
  local target
  for target in $(ls tests/fuzz/corpus); do
    bash scripts/fuzz.sh "$target" "$fuzz_seconds"
  done
}

bash scripts/install-deps.sh
stage build build_release
stage ctest ctest --test-dir build --output-on-failure -j2
if [[ "${SCX_HARDENING:-1}" == 1 ]]; then
  stage sanitizers sanitizer_suite
  stage fuzz fuzz_smoke
fi
