#!/usr/bin/env bash
# frametimes: the GLSL frame-time tests alone (each poster scene, both GLSL paths, 1080p and 4K)
#
# GlslFrameTimes prints each poster scene's frame time on both GLSL paths at 1920x1080 and
# 3840x2160 with the card's name. Those tests come last in isotrace_glsl_gpu_tests, so a short
# quick stage is the one to cut them off: this stage runs them on their own. The log goes to
# $OUT; FRAMETIMES_FILTER picks other tests, FRAMETIMES_TIMEOUT bounds the run (default 150 s).
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/frametimes}"
mkdir -p "$out"
# shellcheck source=/dev/null  # the bundle's (scripts/make-bundle.sh writes it)
source bundle/env.sh
ISOTRACE_CACHE_DIR="$(mktemp -d)"
export ISOTRACE_CACHE_DIR
timeout "${FRAMETIMES_TIMEOUT:-150}" bundle/bin/isotrace_glsl_gpu_tests \
  --gtest_filter="${FRAMETIMES_FILTER:-*GlslFrameTimes*}" >"$out/frametimes.log" 2>&1
grep -E '^FRAME-TIME|^\[  (FAILED|PASSED) |tests? from .* ran' "$out/frametimes.log"
