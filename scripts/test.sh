#!/usr/bin/env bash
# Installs what is needed, builds everything (tests, benchmarks, CLI) and runs the whole test suite.
# The sanitizer build (`cmake --preset asan`) and the fuzz targets (scripts/fuzz.sh) run on demand:
# they are not yet a CI stage (see issue 21).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
