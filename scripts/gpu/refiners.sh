#!/usr/bin/env bash
# refiners: every refiner on the torus and blobby, cuda and glsl-compute, time against error
#
# Every refiner on the poster's torus and blobby at 1920x1080, on cuda and glsl-compute, with
# the Taylor test at each scene's step: frame time (GPU median, ms), wall median, evaluations
# per pixel and the error against the certified reference (|dt| median and p99, wrong pixels).
# One `isotrace bench` per scene; the table printed last has one row per scene x path x
# refiner. ISOTRACE (default bundle/isotrace) is the binary, REFINER_SIZE a smaller size to try
# the script where there is no GPU; the CSVs and logs go to $OUT.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
iso="${ISOTRACE:-bundle/isotrace}"
out="${OUT:-$PWD/gpu-out/refiners}"
frames="${REFINER_FRAMES:-50}"
size="${REFINER_SIZE:-1920x1080}"
mkdir -p "$out"
refiners="bisection,ridders,illinois,newton,brent"
rc=0

for scene in torus blobby; do
  "$iso" bench "scenes/poster/$scene.toml" --paths cuda,glsl-compute --sizes "$size" \
    --tests taylor --refiners "$refiners" --warmup 5 --frames "$frames" --accuracy \
    -o "$out/$scene" >"$out/$scene.log" 2>&1 || { tail -n 20 "$out/$scene.log"; rc=1; }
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
exit $rc
