#!/usr/bin/env bash
# On the GPU host, from the repository root with a bundle in bundle/ (scripts/make-bundle.sh):
# the standard measurements of the GPU host, in one command that fits a device lease.
#   1. the gpu-labelled tests and compute-sanitizer memcheck (bundle/gpu-run.sh)
#   2. frame times of cuda (precise and fast-math), glsl and glsl-compute on the poster scenes
#      at 1920x1080 and 3840x2160, diffed against cpu
#   3. `isotrace bench --poster` at 1920x1080, 300 frames a row (the poster's table)
#   4. `isotrace compare` on the default scene with every path (the README's main job)
# Each stage appends its table to $OUT/summary.txt and refreshes $OUT/results.tgz as soon as it
# ends, so a lease that runs out still returns what was measured.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-measure-out}"
res="$(mktemp -d)"
iso=bundle/isotrace
frames="${GPU_MEASURE_FRAMES:-30}"
poster_frames="${GPU_MEASURE_POSTER_FRAMES:-300}"
mkdir -p "$out"
summary="$out/summary.txt"
: >"$summary"

stage_done() {  # $1: title; stdin: the stage's table
  { echo; echo "=== $1 ==="; cat; } | tee -a "$summary"
  # Without the EXR images (full float, every channel; the PNGs beside them stay): with them the
  # archive came to more than the 16 MiB a file may have to come back from a device call.
  tar czf "$out/results.tgz" --exclude='*.exr' -C "$res" .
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

bundle/gpu-run.sh --out "$res/gpu-run" >/dev/null 2>&1
gpu_rc=$?
stage_done "gpu tests and memcheck" <"$res/gpu-run/summary.txt"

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
exit $gpu_rc
