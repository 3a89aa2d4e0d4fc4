#!/usr/bin/env bash
# Issue 14, item 1 on the GPU host: every refiner on the poster's scenes at 1920x1080, on cuda and
# glsl-compute, with the Taylor test at each scene's step: frame time (GPU median, ms), wall
# median, evaluations per pixel and the error against the certified reference (|dt| median and
# p99, wrong pixels). One `isotrace bench` per scene; the table printed last has one row per
# scene x path x refiner.
# Usage, from the repository root of an unpacked bundle: scripts/gpu-refiners.sh [ISOTRACE] [OUT]
#   defaults: bundle/isotrace, $OUT/gpu-refiners (out/gpu-refiners without $OUT)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
iso="${1:-bundle/isotrace}"
out="${2:-${OUT:-out}/gpu-refiners}"
frames="${REFINER_FRAMES:-50}"
size="${REFINER_SIZE:-1920x1080}"  # a smaller one to try the script where there is no GPU
mkdir -p "$out"
refiners="bisection,ridders,illinois,newton,brent"

for scene in torus blobby; do
  "$iso" bench "scenes/poster/$scene.toml" --paths cuda,glsl-compute --sizes "$size" \
    --tests taylor --refiners "$refiners" --warmup 5 --frames "$frames" --accuracy \
    -o "$out/$scene" >"$out/$scene.log" 2>&1 || { cat "$out/$scene.log"; exit 1; }
done

# The table: scene, path, device, refiner, GPU p50 ms, wall p50 ms, evals/pixel, |dt| median,
# |dt| p99, wrong pixels, read from each bench's CSV (bench_csv_columns and the acc.* columns
# of --accuracy) by their header names.
python3 - "$out" <<'PY'
import csv, sys, pathlib
out = pathlib.Path(sys.argv[1])
cols = ["scene", "path", "device", "refine", "gpu_p50_ms", "wall_p50_ms", "evals_per_pixel",
        "acc.dt.median", "acc.dt.p99", "acc.wrong_pixels"]
print("| " + " | ".join(cols) + " |")
print("|" + " --- |" * len(cols))
for f in sorted(out.glob("*.csv")):
    for row in csv.DictReader(open(f)):
        print("| " + " | ".join(row.get(c, "?") for c in cols) + " |")
PY
