#!/usr/bin/env bash
# The README's two commands, and a part of one. `demo`: set up, build, compare every path on the
# default scene. `test`: set up, build, run the whole test suite through CTest, then build the
# `asan` preset (ASan + UBSan) and run its cpu-labelled tests; CI (.ci/run) runs exactly this, so
# it ends in the sanitizer run's CTest summary. `sanitize`: set up, run the sanitizer part alone.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

what="${1:-}"
case "$what" in
  demo | test | sanitize) ;;
  *) echo "usage: scripts/dev.sh demo|test|sanitize" >&2; exit 2 ;;
esac

bash scripts/setup.sh
jobs="$(nproc 2>/dev/null || echo 2)"

# The sanitizer suite: a build of its own (build/asan) and every cpu-labelled test, none split
# off or sampled. On a 2-core machine with no GPU, shared with other builds, the clean build took
# 17 to 19 minutes and the tests 3, and all of `test` from a clean clone 33 (README, "The
# sanitizer run"): well inside CI's 90. The gpu-labelled tests are left out: without a GPU they
# only skip. Leaks are checked against tests/sanitizers/lsan.supp (GL drivers only).
sanitizer_suite() {
  cmake --preset asan
  cmake --build --preset asan -j "$jobs"
  ctest --preset asan -L cpu -j "$jobs"
}

if [[ "$what" == sanitize ]]; then
  sanitizer_suite
  exit 0
fi

cmake --preset default
cmake --build --preset default -j "$jobs"

if [[ "$what" == test ]]; then
  ctest --preset default -j "$jobs"
  sanitizer_suite
else
  # Every path this machine can run (CPU only: cpu, glsl and glsl-compute on llvmpipe; a GPU
  # host: cuda too); the others are named with the reason. The summary ends with the report.
  # The size is chosen for the machine: below 8 cores, 640x360, where a 2-core machine without
  # a GPU renders the reference (every pixel certified, as at any size) and the three paths
  # in well under a minute; the scene's own 1280x720 takes over two there (README, "Two
  # commands"). DEMO_SIZE=WIDTHxHEIGHT chooses another.
  size="${DEMO_SIZE:-}"
  if [[ -z "$size" && "$jobs" -lt 8 ]]; then size=640x360; fi
  ./build/default/compare/isotrace compare scenes/default.toml --paths all \
    ${size:+--size "$size"} -o out/compare
fi
