#!/usr/bin/env bash
# quick: every gpu-labelled test in three processes side by side, one a binary; no memcheck
#
# The same tests as the tests stage, one process a test binary instead of one a test, run side by
# side, without compute-sanitizer and the agreement summary: the tests in the least time.
# Prints each binary's failures and its totals, and the slowest tests. The logs are written
# straight into $OUT, so that a run cut off at its bound (scripts/gpu.sh's share) still keeps
# what ran; QUICK_TIMEOUT (default 150 s) bounds each binary and must sit below that share.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/quick}"
mkdir -p "$out"
# shellcheck source=/dev/null  # the bundle's (scripts/make-bundle.sh writes it)
source bundle/env.sh
ISOTRACE_CACHE_DIR="$(mktemp -d)"
export ISOTRACE_CACHE_DIR
limit="${QUICK_TIMEOUT:-150}"
# The tests that decide the GL path's double uniform block (where the driver places a double
# member, shader_path/uniform_block.h) first, alone, so that they report even when the whole run
# does not fit its bound.
timeout 60 bundle/bin/isotrace_glsl_gpu_tests --gtest_filter='Std140Probe*:UniformBlock*:*GlslDouble*' \
  >"$out/first.log" 2>&1
echo "== first: Std140Probe*:UniformBlock*:*GlslDouble*"
grep -E '^\[ +(OK|FAILED|SKIPPED) +\]|tests? from .* ran' "$out/first.log" | tail -n 12
grep -E "^  .*(std140 |block [0-9]+ bytes)" "$out/first.log" | head -n 60
binaries=(isotrace_cuda_gpu_tests isotrace_glsl_gpu_tests isotrace_viewer_gpu_tests)
for b in "${binaries[@]}"; do
  timeout "$limit" "bundle/bin/$b" --gtest_also_run_disabled_tests \
    >"$out/$b.log" 2>&1 &
done
wait
for b in "${binaries[@]}"; do
  echo "== $b"
  grep -E '^\[  (FAILED|PASSED|SKIPPED) ' "$out/$b.log" | sort | uniq | head -n 20
  grep -E 'tests? from .* ran|^Failure|exception' "$out/$b.log" | tail -n 3
  echo "$(grep -c '^\[       OK \]' "$out/$b.log") ok, last started: $(grep '^\[ RUN' "$out/$b.log" | tail -n 1)"
done
echo "== slowest"
cat "$out"/isotrace_*.log | grep -E '^\[       OK \] .* \([0-9]+ ms\)$' |
  sed -E 's/^\[       OK \] (.*) \(([0-9]+) ms\)$/\2 \1/' | sort -rn | head -n 6
# Exit status: 1 when a test failed.
! grep -q '^\[  FAILED  \]' "$out/first.log" "$out"/isotrace_*.log
