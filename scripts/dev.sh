#!/usr/bin/env bash
# The README's two commands, and a part of one. `demo`: set up, build, compare every path on the
# default scene. `test`: set up, build, run the whole test suite through CTest, then build the
# `asan` preset (ASan + UBSan) and run its cpu-labelled tests; CI (.ci/run) runs exactly this, so
# its part of CI's log ends in the sanitizer run's CTest summary. `sanitize`: set up, run the
# sanitizer part alone.
#
# Where ISOTRACE_STAGE_TIMES names a file, each part appends "COMMAND: PART<TAB>SECONDS" to it
# as it ends (.ci/run prints them).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

what="${1:-}"
case "$what" in
  demo | test | sanitize) ;;
  *) echo "usage: scripts/dev.sh demo|test|sanitize" >&2; exit 2 ;;
esac

jobs="$(nproc 2>/dev/null || echo 2)"

# stage NAME COMMAND...: runs COMMAND, then records how long it took (see above).
stage() {
  local name="$1" start=$SECONDS
  shift
  "$@"
  if [[ -n "${ISOTRACE_STAGE_TIMES:-}" ]]; then
    printf '%s: %s\t%s\n' "$what" "$name" "$((SECONDS - start))" >>"$ISOTRACE_STAGE_TIMES"
  fi
}

stage setup bash scripts/setup.sh

# The sanitizer suite: a build of its own (build/asan) and the cpu-labelled tests. The
# gpu-labelled tests are left out: without a GPU they only skip. The sweeps over every scene
# whose time is Mesa's or the host compiler's, which the sanitizers do not instrument, take a
# sample of the scenes there (tests/support/scene_files.h, sanitizer_sample). Leaks are checked
# against tests/sanitizers/lsan.supp (GL drivers only).
sanitizer_suite() {
  stage "asan configure" cmake --preset asan
  stage "asan build" cmake --build --preset asan -j "$jobs"
  stage "asan suite" ctest --preset asan -L cpu -j "$jobs"
}

if [[ "$what" == sanitize ]]; then
  sanitizer_suite
  exit 0
fi

stage configure cmake --preset default
stage build cmake --build --preset default -j "$jobs"

if [[ "$what" == test ]]; then
  stage suite ctest --preset default -j "$jobs"
  sanitizer_suite
else
  # Every path this machine can run (CPU only: cpu, glsl and glsl-compute on llvmpipe; a GPU
  # host: cuda too); the others are named with the reason. The summary ends with the report.
  # The size is chosen for the machine: below 8 cores, 640x360, where a 2-core machine without
  # a GPU renders the reference (every pixel certified, as at any size) and the three paths
  # in well under a minute; the scene's own 1280x720 takes over two there.
  # DEMO_SIZE=WIDTHxHEIGHT chooses another.
  size="${DEMO_SIZE:-}"
  if [[ -z "$size" && "$jobs" -lt 8 ]]; then size=640x360; fi
  ./build/default/compare/isotrace compare scenes/default.toml --paths all \
    ${size:+--size "$size"} -o out/compare
fi
