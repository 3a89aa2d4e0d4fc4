#!/usr/bin/env bash
# measure: the standard tables: poster frame times in both math modes, compare, the poster table
#
#   1. frame times of cuda (precise and fast-math), glsl and glsl-compute on the poster scenes
#      at 1920x1080 and 3840x2160, diffed against cpu
#   2. `isotrace compare` on the default scene with every path (the README's main job)
#   3. `isotrace bench --poster` at 1920x1080, 300 frames a row (the poster's table)
# Each part appends its table to $OUT/summary.txt as soon as it ends; the CSVs, logs and images
# go beside it. (The gpu-labelled tests and memcheck are the tests stage.)
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/measure}"
res="$out"
iso=bundle/isotrace
frames="${GPU_MEASURE_FRAMES:-30}"
poster_frames="${GPU_MEASURE_POSTER_FRAMES:-300}"
mkdir -p "$out"
summary="$out/summary.txt"
: >"$summary"

stage_done() {  # $1: title; stdin: the part's table
  { echo; echo "=== $1 ==="; cat; } | tee -a "$summary"
}

csv_table() {  # $1: a bench CSV -> the columns worth reading
  python3 - "$1" <<'PY'
import csv, sys
cols = ["scene", "path", "test", "refine", "width", "height", "cuda_math", "specialize", "gpu_p50_ms",
        "gpu_std_ms", "wall_p50_ms", "hit_mismatches", "median_abs_dz", "psnr_db", "error"]
print("  ".join(c[:10].ljust(10) for c in cols))
for r in csv.DictReader(open(sys.argv[1])):
    print("  ".join(str(r.get(c, ""))[:10].ljust(10) for c in cols))
PY
}

nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.mem --format=csv >"$res/device.txt" 2>&1
stage_done "device" <"$res/device.txt"

for mode in precise fast; do
  flags="" paths="cuda,glsl,glsl-compute"
  [[ $mode == fast ]] && flags="--fast-math" paths="cuda"
  timeout 200 $iso bench scenes/poster/three-spheres.toml scenes/poster/torus.toml \
    scenes/poster/blobby.toml --paths "$paths" --sizes 1920x1080 3840x2160 --warmup 5 \
    --frames "$frames" $flags -o "$res/frames-$mode" >"$res/frames-$mode.log" 2>&1
  { csv_table "$res/frames-$mode.csv" || tail -n 5 "$res/frames-$mode.log"; } |
    stage_done "frame times, ms ($mode math for cuda)"
done

timeout 120 $iso compare scenes/default.toml --paths all -o "$res/compare" >"$res/compare.log" 2>&1
tail -n 25 "$res/compare.log" | stage_done "compare, default scene, every path"

timeout 300 $iso bench --poster --paths cuda,glsl,glsl-compute --sizes 1920x1080 \
  --frames "$poster_frames" -o "$res/poster" >"$res/poster.log" 2>&1
{ cat "$res/poster.md" 2>/dev/null || tail -n 5 "$res/poster.log"; } | stage_done "poster table"
# Exit status: 1 when a part left no table.
[[ -f "$res/frames-precise.csv" && -f "$res/frames-fast.csv" && -f "$res/poster.md" ]]
