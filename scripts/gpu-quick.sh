#!/usr/bin/env bash
# On the GPU host, from the repository root with bundle/ unpacked (docs/gpu-host.md): every
# gpu-labelled test in three processes, one a test binary, run side by side, instead of one
# process a test as bundle/gpu-run.sh does (which also runs compute-sanitizer and the
# agreement summary). For a lease too short for gpu-run.sh; the same tests, no memcheck.
# Prints each binary's failures and its totals. The logs are written straight into $OUT, so a
# caller that cuts this script off (gpu-session.sh's stage limit) still packs what ran;
# QUICK_TIMEOUT (default 150 s) bounds each binary and must sit below that limit.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-quick-out}"
mkdir -p "$out"
source bundle/env.sh
export ISOTRACE_CACHE_DIR="$(mktemp -d)"
limit="${QUICK_TIMEOUT:-150}"
# The tests that decide the GL double uniform block (issue 14) first, alone, so that they report
# even when the whole run does not fit.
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
