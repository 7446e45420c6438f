#!/usr/bin/env bash
# Installs every Debian 12 package that scx's build, tests and main job need. Idempotent:
# packages already present are skipped by apt-get; runs through sudo when not root.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake pkg-config ccache git
  # libraries of the fixed stack (README, Architecture)
  libeigen3-dev liboctomap-dev libfcl-dev libompl-dev libceres-dev libsundials-dev
  libtorch-dev libembree-dev libassimp-dev
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev libspdlog-dev libfmt-dev libstb-dev zlib1g-dev libssl-dev
  # OMPL 1.5.2's CMake config names these boost .so files
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  # tests, benchmarks, plots
  libgtest-dev libgmock-dev libbenchmark-dev gnuplot-nox
  # the viewer's browser test (viewer/browser_test/) drives Debian's Chromium headless
  chromium
  # sweeps on a cluster: a single-node Slurm for the tests (scripts/slurm-local.sh, auth/none, so
  # no munge); jq and procps for scripts/kill-resume-check.sh
  slurm-wlm jq procps
  # the sanitizer build and the libFuzzer targets (`cmake --preset asan`, scripts/fuzz.sh): clang,
  # its ASan/UBSan/libFuzzer runtimes, llvm-symbolizer for readable reports
  clang libclang-rt-14-dev llvm-14
  # the code's layout (.clang-format), checked by the code_formatted ctest
  clang-format-14
)
# The viewer (viewer/) is bundled with node >= 20 and npm: the machine's own where present (Debian's
# npm package conflicts with a node installed outside Debian's packages), Debian's only where none is.
command -v node >/dev/null 2>&1 || packages+=(nodejs npm)

if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
if command -v node >/dev/null 2>&1 && [ "$node_major" -lt 20 ]; then
  echo "install-deps: node $(node --version) is older than 20, which the viewer's bundler (vite 8) needs:" \
       "scx builds and tests without the viewer (scx view)" >&2
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
