#!/usr/bin/env bash
# Runs ON the GPU host, in one command: the gpu-labelled tests, compute-sanitizer memcheck of the
# cuda kernel, and the GPU benchmarks; prints a short table last.
#
#   bundle/gpu-run.sh                 from a bundle made by scripts/make-bundle.sh (any folder)
#   scripts/gpu-run.sh --build DIR    from a repository with a build (CTest's gpu label)
#
# options: --out DIR      logs, bench.tsv and summary.txt (default: $OUT if set, else ./gpu-run-out)
#          --quick        benchmarks at 1920x1080 only, fewer frames
#          --no-memcheck  --no-bench  --no-tests
# Exit status: 0 when no test failed and memcheck found nothing, else 1.
set -uo pipefail

here="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd)"
out="${OUT:-$PWD/gpu-run-out}"
build=""
quick=0 memcheck=1 bench=1 tests=1
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --build) build="$(realpath "$2")"; shift 2 ;;
    --quick) quick=1; shift ;;
    --no-memcheck) memcheck=0; shift ;;
    --no-bench) bench=0; shift ;;
    --no-tests) tests=0; shift ;;
    -h | --help) sed -n '2,/^set -uo/p' "$0" | sed '$d'; exit 0 ;;
    *) echo "gpu-run: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
out="$(cd "$out" && pwd)"
log="$out/gpu-run.log"
: >"$log"
say() { echo "gpu-run: $*" | tee -a "$log"; }

# Modules compiled by NVRTC are cached; a private cache, outside $out (whose files the device
# tool carries back, eight at most), leaves the user's alone and starts empty.
scratch="$(mktemp -d "${TMPDIR:-/tmp}/isotrace-gpu-run.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
export ISOTRACE_CACHE_DIR="$scratch/module-cache"

# --- Where things are: a bundle, or a repository build ---
if [[ -x "$here/bin/isotrace" && -f "$here/gpu-tests.txt" ]]; then
  root="$here"
  bin="$here/bin"
  source "$here/env.sh"
  test_list="$here/gpu-tests.txt"
else
  root="$(cd "$here/.." && pwd)"
  if [[ -z "$build" ]]; then
    for b in "$root/build/bundle" "$root/build/default"; do [[ -d "$b" ]] && { build="$b"; break; }; done
  fi
  [[ -d "$build" ]] || { echo "gpu-run: no bundle here and no build (give --build DIR)" >&2; exit 2; }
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
isotrace="$(find_exe isotrace)"
gpu_tests_bin="$(find_exe isotrace_cuda_gpu_tests)"
bench_bin="$(find_exe isotrace_gpu_bench)"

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

# --- 3. Benchmarks: `isotrace bench` once it exists, else the stand-in, else `isotrace render` ---
bench_table=""
if ((bench)); then
  sizes="1920x1080,3840x2160" frames=30 warmup=5
  ((quick)) && sizes="1920x1080" frames=10 warmup=3
  # A subcommand is listed in the CLI's own help (`bench --help` alone would print the main
  # help and succeed even where no bench exists).
  if [[ -n "$isotrace" ]] && "$isotrace" --help 2>/dev/null | grep -qE '^[[:space:]]+bench([[:space:]]|$)'; then
    say "benchmarks: isotrace bench ${ISOTRACE_BENCH_ARGS:-}"
    # shellcheck disable=SC2086
    (cd "$root" && "$isotrace" bench ${ISOTRACE_BENCH_ARGS:-}) 2>&1 | tee "$out/bench.txt" >>"$log"
    bench_table="$(tail -n 30 "$out/bench.txt")"
  elif [[ -n "$bench_bin" ]]; then
    say "benchmarks: isotrace_gpu_bench --sizes $sizes --frames $frames --warmup $warmup"
    (cd "$root" && timeout 600 "$bench_bin" --sizes "$sizes" --frames "$frames" --warmup "$warmup" \
      --tsv "$out/bench.tsv") >>"$log" 2>&1
    bench_table="$(awk -F'\t' 'NR == 1 {printf "%-14s %-10s %-15s %8s %8s %8s %9s  %s\n", "scene", "size", "path", "gpu p50", "gpu std", "gpu p95", "wall p50", "status"; next}
      {printf "%-14s %-10s %-15s %8s %8s %8s %9s  %s\n", $1, $2, $3, $6, $7, $8, $9, substr($11, 1, 60)}' "$out/bench.tsv")"
  elif [[ -n "$isotrace" ]]; then
    say "benchmarks: isotrace render (last frame's wall time only)"
    bench_table="$(printf '%-14s %-10s %-15s %s\n' scene size path 'last frame wall ms')"
    for scene in "$root"/scenes/poster/*.toml; do
      for size in ${sizes//,/ }; do
        for p in cuda "cuda --fast-math" glsl glsl-compute; do
          # shellcheck disable=SC2086
          line="$(cd "$root" && "$isotrace" render "$scene" --path $p --size "$size" --warmup "$warmup" \
            --frames "$frames" -o "$out/.frame.exr" 2>&1 | tail -n1)"
          echo "$line" >>"$log"
          ms="$(sed -nE 's/.*last frame ([0-9.]+) ms.*/\1/p' <<<"$line")"
          bench_table+=$'\n'"$(printf '%-14s %-10s %-15s %s' "$(basename "$scene" .toml)" "$size" "${p// /}" "${ms:-${line:0:60}}")"
        done
      done
    done
    rm -f "$out/.frame.exr"
  else
    bench_table="(no isotrace binary found)"
  fi
fi

# --- 4. The table, last ---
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
  if ((bench)); then
    echo "frame times, ms (median, std; wall includes readback):"
    sed 's/^/  /' <<<"$bench_table"
  fi
} | tee "$out/summary.txt" | tee -a "$log"
((failed == 0 && memcheck_failed == 0))
