#!/usr/bin/env bash
# The fuzz targets of tests/fuzz (docs/fuzzing.md), built with the `fuzz` preset (clang,
# libFuzzer, ASan + UBSan).
#
#   scripts/fuzz.sh TARGET [SECONDS] [JOBS]   fuzz one target (or `all`, one after another) for
#                                             SECONDS each (default 1800) in JOBS processes
#   scripts/fuzz.sh --ci                      configure, build, and run CI's bounded slices
#   scripts/fuzz.sh --build                   configure and build the targets only
#   scripts/fuzz.sh --list                    the targets
#
# A run starts from the stored corpus (tests/fuzz/corpus/TARGET, plus the scene files for
# scene_loader) and from what earlier runs kept in build/fuzz/work/TARGET, which it grows.
# Findings (crash-*, leak-*, timeout-*, oom-*) land in build/fuzz/findings/TARGET/ and the log
# in build/fuzz/logs/; the last lines printed say how long it ran and what it found.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

targets=(scene_loader expression derivative image_metadata emitters)
build="$root/build/fuzz"

usage() {
  sed -n '5,9p' "${BASH_SOURCE[0]}" | sed 's/^# //' >&2
  exit 2
}

configure_and_build() {
  command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (scripts/setup.sh installs it)" >&2; exit 1; }
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz -j "${FUZZ_BUILD_JOBS:-2}"
}

max_len_of() {
  case "$1" in
    emitters) echo 512 ;;  # NVRTC costs a second an input; longer ones cost minutes
    *) echo 4096 ;;
  esac
}

dict_of() {
  case "$1" in
    scene_loader) echo scene.dict ;;
    image_metadata) echo metadata.dict ;;
    *) echo expression.dict ;;
  esac
}

seeds_of() {
  echo "tests/fuzz/corpus/$1"
  if [[ "$1" == scene_loader ]]; then echo scenes; echo tests/scene/bad; fi
}

run_target() {
  local target="$1" seconds="$2" jobs="$3"
  local work="$build/work/$target" findings="$build/findings/$target" logs="$build/logs"
  mkdir -p "$work" "$findings" "$logs"
  local log="$logs/$target-$(date +%Y%m%d-%H%M%S).log"
  local extra=()
  ((jobs > 1)) && extra=(-jobs="$jobs" -workers="$jobs")
  echo "fuzz: $target for ${seconds}s in $jobs process(es); log $log"
  local start=$SECONDS status=0
  # mapfile keeps the seed folders as separate arguments.
  local seeds
  mapfile -t seeds < <(seeds_of "$target")
  (cd "$findings" && \
    LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp" \
    "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -timeout=120 -rss_limit_mb=3072 \
      -max_len="$(max_len_of "$target")" -print_final_stats=1 -dict="$root/tests/fuzz/dict/$(dict_of "$target")" \
      -artifact_prefix="$findings/" "${extra[@]}" "$work" "${seeds[@]/#/$root/}") \
    >"$log" 2>&1 || status=$?
  local found
  found=$(find "$findings" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  local runs
  runs=$({ grep -ho 'stat::number_of_executed_units: *[0-9]*' "$log" "$findings"/fuzz-*.log 2>/dev/null || true; } | awk '{s+=$2} END {print s+0}')
  echo "fuzz: $target ran $((SECONDS - start))s, $runs inputs, exit $status, $found finding(s) in $findings"
  return "$status"
}

# Everything runs from main, called on the last line: bash reads a script as it goes, and a
# run lasts hours, so an edit to this file during one must not change what it runs next.
main() {
  case "${1:-}" in
    --list) printf '%s\n' "${targets[@]}" ;;
    --ci)
      configure_and_build
      ctest --preset fuzz
      ;;
    --build) configure_and_build ;;
    "" | -h | --help) usage ;;
    *)
      target="$1" seconds="${2:-1800}" jobs="${3:-1}"
      configure_and_build >/dev/null
      if [[ "$target" == all ]]; then
        status=0
        for t in "${targets[@]}"; do run_target "$t" "$seconds" "$jobs" || status=1; done
        exit "$status"
      fi
      [[ " ${targets[*]} " == *" $target "* ]] || { echo "fuzz: unknown target '$target' (--list)" >&2; exit 2; }
      run_target "$target" "$seconds" "$jobs"
      ;;
  esac
}

main "$@"; exit
