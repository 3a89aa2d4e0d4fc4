#!/usr/bin/env bash
# tests: the gpu-labelled tests, one process each, and compute-sanitizer memcheck of the cuda kernel
#
# Prints a short table last: the tests' totals and failures, the cuda-against-cpu agreement
# lines, memcheck's verdict (frame times are `isotrace bench`'s: the other stages).
#
#   scripts/gpu/tests.sh              with a bundle in bundle/ (scripts/make-bundle.sh), as
#                                     scripts/gpu.sh runs it
#   bundle/gpu-tests.sh               the same, the copy inside a bundle (any folder)
#   scripts/gpu/tests.sh --build DIR  from a repository with a build (CTest's gpu label)
#
# options: --out DIR      logs and summary.txt (default: $OUT if set, else ./gpu-tests-out)
#          --no-memcheck  --no-tests
# Exit status: 0 when no test failed and memcheck found nothing, else 1.
set -uo pipefail

here="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd)"
out="${OUT:-$PWD/gpu-tests-out}"
build=""
memcheck=1 tests=1
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --build) build="$(realpath "$2")"; shift 2 ;;
    --no-memcheck) memcheck=0; shift ;;
    --no-tests) tests=0; shift ;;
    -h | --help) sed -n '2,/^set -uo/p' "$0" | sed '$d'; exit 0 ;;
    *) echo "gpu-tests: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
out="$(cd "$out" && pwd)"
log="$out/run.log"
: >"$log"
say() { echo "gpu-tests: $*" | tee -a "$log"; }

# Modules compiled by NVRTC are cached; a private cache, outside $out (which holds the results
# alone), leaves the user's alone and starts empty, so every run compiles what it times.
scratch="$(mktemp -d "${TMPDIR:-/tmp}/isotrace-gpu-tests.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
export ISOTRACE_CACHE_DIR="$scratch/module-cache"

# --- Where things are: this bundle, the repository's bundle/, or a repository build ---
bundle=""
if [[ -x "$here/bin/isotrace" && -f "$here/gpu-tests.txt" ]]; then
  bundle="$here"
elif [[ -z "$build" && -x "$here/../../bundle/bin/isotrace" && -f "$here/../../bundle/gpu-tests.txt" ]]; then
  bundle="$(cd "$here/../../bundle" && pwd)"
fi
if [[ -n "$bundle" ]]; then
  root="$bundle"
  bin="$bundle/bin"
  # shellcheck source=/dev/null  # the bundle's (scripts/make-bundle.sh writes it)
  source "$bundle/env.sh"
  test_list="$bundle/gpu-tests.txt"
else
  root="$(cd "$here/../.." && pwd)"
  if [[ -z "$build" ]]; then
    for b in "$root/build/bundle" "$root/build/default"; do [[ -d "$b" ]] && { build="$b"; break; }; done
  fi
  [[ -d "$build" ]] || { echo "gpu-tests: no bundle and no build (give --build DIR)" >&2; exit 2; }
  bin="$build"
  export ISOTRACE_SOURCE_DIR="$root"
  test_list="$scratch/gpu-tests.txt"
  ctest --test-dir "$build" -L gpu --show-only=json-v1 | python3 -c '
import json, sys
for t in json.load(sys.stdin).get("tests", []):
    if t.get("command"): print("\t".join([t["name"].split("  # ")[0]] + t["command"]))' >"$test_list"
fi
find_exe() {  # a target name -> its path in the bundle or the build
  if [[ -x "$bin/$1" ]]; then echo "$bin/$1"; else find "$bin" -type f -name "$1" -perm -u+x -not -path '*/CMakeFiles/*' 2>/dev/null | head -n1; fi
}
gpu_tests_bin="$(find_exe isotrace_cuda_gpu_tests)"

device="$(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null | head -n1)"
say "device: ${device:-unknown (nvidia-smi not found)}; results in $out"

# --- 1. gpu-labelled tests ---
passed=0 failed=0 skipped=0
failed_names=()
agreement=()
if ((tests)); then
  say "running the gpu-labelled tests from $test_list"
  while IFS=$'\t' read -r -a f; do
    [[ ${#f[@]} -ge 2 && "${f[0]}" != \#* ]] || continue
    name="${f[0]}" exe="${f[1]}"
    [[ "$exe" == */* ]] || exe="$bin/$exe"
    t_log="$(mktemp)"
    (cd "$root" && timeout 600 "$exe" "${f[@]:2}") >"$t_log" 2>&1
    rc=$?
    if ((rc == 0)) && grep -q '\[  SKIPPED \]' "$t_log"; then
      skipped=$((skipped + 1)); status=SKIP
    elif ((rc == 0)); then
      passed=$((passed + 1)); status=PASS
    else
      failed=$((failed + 1)); status=FAIL; failed_names+=("$name")
    fi
    echo "[$status] $name" | tee -a "$log"
    { echo "----- $name (exit $rc)"; cat "$t_log"; } >>"$out/tests.log"
    while IFS= read -r line; do agreement+=("$line"); done < <(grep -E 'hit mismatches' "$t_log")
    rm -f "$t_log"
  done <"$test_list"
fi

# --- 2. compute-sanitizer memcheck on the cuda kernel (poster scenes, both math modes) ---
memcheck_result="not run"
memcheck_failed=0
sanitizer="$(command -v compute-sanitizer || true)"
[[ -n "$sanitizer" ]] || { [[ -x /usr/local/cuda/bin/compute-sanitizer ]] && sanitizer=/usr/local/cuda/bin/compute-sanitizer; }
if ((memcheck)); then
  if [[ -z "$sanitizer" ]]; then
    memcheck_result="not run (compute-sanitizer not found)"
  elif [[ -z "$gpu_tests_bin" ]]; then
    memcheck_result="not run (isotrace_cuda_gpu_tests not built)"
  else
    say "compute-sanitizer memcheck"
    (cd "$root" && timeout 600 "$sanitizer" --tool memcheck --leak-check full --error-exitcode 3 \
      "$gpu_tests_bin" --gtest_filter='Poster/CudaVsCpu.*') >"$out/memcheck.log" 2>&1
    rc=$?
    summary="$(grep -E 'ERROR SUMMARY' "$out/memcheck.log" | tail -n1 | sed 's/^=*\s*//')"
    if ((rc == 0)) && grep -q '\[  SKIPPED \]' "$out/memcheck.log"; then
      memcheck_result="skipped (no CUDA device)"
    elif ((rc == 0)); then
      memcheck_result="clean (${summary:-no errors})"
    else
      memcheck_result="FAILED (exit $rc; ${summary:-see memcheck.log})"
      memcheck_failed=1
    fi
    say "memcheck: $memcheck_result"
  fi
fi

# --- 3. The table, last ---
{
  echo
  echo "=== isotrace GPU run: ${device:-unknown device} ==="
  if ((tests)); then
    echo "gpu-labelled tests: $passed passed, $failed failed, $skipped skipped"
    for n in "${failed_names[@]}"; do echo "  FAILED: $n"; done
  fi
  if ((${#agreement[@]})); then
    echo "cuda vs cpu, 320x180 (limits: hit mismatches <= 0.1 %, median |dZ| <= 1e-4):"
    for a in "${agreement[@]}"; do echo "  $a"; done
  fi
  echo "memcheck: $memcheck_result"
} | tee "$out/summary.txt" | tee -a "$log"
((failed == 0 && memcheck_failed == 0))
