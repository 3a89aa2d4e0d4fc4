#!/usr/bin/env bash
# On the GPU host, from the repository root with bundle/ unpacked (docs/gpu-host.md): the GLSL
# frame-time tests alone (GlslFrameTimes: each poster scene on both GLSL paths at 1920x1080 and
# 3840x2160, printed with the card's name), which come last in isotrace_glsl_gpu_tests and are
# the ones a short `quick` stage cuts off. The log goes to $OUT.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-frametimes-out}"
mkdir -p "$out"
source bundle/env.sh
export ISOTRACE_CACHE_DIR="$(mktemp -d)"
timeout "${FRAMETIMES_TIMEOUT:-150}" bundle/bin/isotrace_glsl_gpu_tests \
  --gtest_filter="${FRAMETIMES_FILTER:-*GlslFrameTimes*}" >"$out/frametimes.log" 2>&1
grep -E '^FRAME-TIME|^\[  (FAILED|PASSED) |tests? from .* ran' "$out/frametimes.log"
