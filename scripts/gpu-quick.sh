#!/usr/bin/env bash
# On the GPU host, from the repository root with bundle/ unpacked (docs/gpu-host.md): every
# gpu-labelled test in three processes, one a test binary, run side by side, instead of one
# process a test as bundle/gpu-run.sh does (which also runs compute-sanitizer and the
# agreement summary). For a lease too short for gpu-run.sh; the same tests, no memcheck.
# Prints each binary's failures and its totals; logs go to $OUT/quick.tgz.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-quick-out}"
res="$(mktemp -d)"
mkdir -p "$out"
source bundle/env.sh
export ISOTRACE_CACHE_DIR="$res/module-cache"
limit="${QUICK_TIMEOUT:-150}"
binaries=(isotrace_cuda_gpu_tests isotrace_glsl_gpu_tests isotrace_viewer_gpu_tests)
for b in "${binaries[@]}"; do
  timeout "$limit" "bundle/bin/$b" --gtest_also_run_disabled_tests --gtest_brief=1 \
    >"$res/$b.log" 2>&1 &
done
wait
for b in "${binaries[@]}"; do
  echo "== $b"
  grep -E '^\[  (FAILED|PASSED|SKIPPED) ' "$res/$b.log" | sort | uniq | head -n 20
  grep -E 'tests? from .* ran|^Failure|exception' "$res/$b.log" | tail -n 3
done
tar czf "$out/quick.tgz" -C "$res" --exclude=module-cache .
