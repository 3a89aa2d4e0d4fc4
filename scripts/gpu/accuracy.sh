#!/usr/bin/env bash
# accuracy: the reference's error columns (poster and hard scenes) and the Pareto figures
#
#   1. `isotrace bench` with the reference's error columns: poster scenes and hard cases on cuda
#      and glsl-compute, at GPU_ACCURACY_SIZE (default 320x180)
#   2. the Pareto figures (scripts/pareto-figures.sh) on cuda and glsl-compute at 640x360
# The tables go to stdout, the CSVs, logs and figures to $OUT. (The viewer's interop tests are
# gpu-labelled: the tests stage runs them.)
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/accuracy}"
res="$out"
mkdir -p "$out"
size="${GPU_ACCURACY_SIZE:-320x180}"

timeout 60 bundle/isotrace bench scenes/poster/*.toml scenes/hard/*.toml --paths cuda,glsl-compute \
  --sizes "$size" --warmup 2 --frames 10 -o "$res/accuracy" >"$res/accuracy.log" 2>&1
bench_rc=$?
echo "=== accuracy against the reference, $size (exit $bench_rc) ==="
python3 - "$res/accuracy.csv" <<'PY'
import csv, os, sys
if not os.path.exists(sys.argv[1]):
    sys.exit("no accuracy.csv: the bench did not finish (see accuracy.log)")
cols = ["scene", "path", "test", "refine", "gpu_p50_ms", "evals_per_pixel", "acc.missed_roots",
        "acc.false_hits", "acc.wrong_roots", "acc.dt.median", "acc.dt.p99", "acc.invalid_flagged",
        "acc.invalid_shaded", "acc.uncertain"]
print("  ".join(c.replace("acc.", "")[:11].ljust(11) for c in cols))
for r in csv.DictReader(open(sys.argv[1])):
    print("  ".join(str(r.get(c, ""))[:11].ljust(11) for c in cols))
PY

PARETO_FRAMES=11 timeout 90 bash scripts/pareto-figures.sh bundle/isotrace cuda,glsl-compute 640x360 \
  "$res/pareto" >"$res/pareto.log" 2>&1
pareto_rc=$?
echo "=== pareto (exit $pareto_rc) ==="; tail -n 3 "$res/pareto.log"
for f in "$res"/pareto/*.csv; do [[ -f "$f" ]] && { echo "--- $(basename "$f")"; cut -c1-160 "$f"; }; done
((bench_rc == 0 && pareto_rc == 0))
