#!/usr/bin/env bash
# robust: the poster's table with every interval test, each against Taylor's time and roots
#
# The poster's table with every interval test (sign, taylor and those added since: interval,
# affine, lipschitz, amp, descartes) at 1920x1080 on cuda, glsl-compute and glsl, with the
# reference's error columns; then, from its rows, each test's GPU time against Taylor's with
# the same refiner, and its missed roots. The target of docs/methods.md: interval at most 3x
# Taylor's time with 0 missed roots. Logs, CSV, JSON and Markdown go to $OUT.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/robust}"
res="$out"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${GPU_ROBUST_FRAMES:-20}"
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >"$res/device.txt" 2>&1
timeout "${GPU_ROBUST_TIMEOUT:-200}" "$iso" bench --poster --paths cuda,glsl-compute,glsl \
  --sizes 1920x1080 --warmup 5 --frames "$frames" -o "$res/poster" >"$res/poster.log" 2>&1 ||
  tail -n 5 "$res/poster.log"
python3 - "$res/poster.csv" <<'PY' | tee "$res/ratios.txt"
import csv, sys
try:
    rows = list(csv.DictReader(open(sys.argv[1])))
except OSError:
    sys.exit("no poster.csv: the bench did not finish (see poster.log)")
t = {(r["scene"], r["path"], r["test"], r["refine"]): r for r in rows}
def num(r, k):
    try: return float(r.get(k, "") or "nan")
    except ValueError: return float("nan")
print(f'{"scene":14} {"path":13} {"test+refine":22} {"gpu p50 ms":>10} {"x taylor":>8} {"evals/px":>9} {"splits/px":>9} {"missed":>7} {"wrong":>6}')
for (scene, path, test, refine), r in sorted(t.items()):
    base = t.get((scene, path, "taylor", refine))
    ms = num(r, "gpu_p50_ms")
    ratio = ms / num(base, "gpu_p50_ms") if base else float("nan")
    print(f'{scene:14} {path:13} {test + "+" + refine:22} {ms:10.3f} {ratio:8.2f} {num(r, "evals_per_pixel"):9.1f} '
          f'{num(r, "splits_per_pixel"):9.2f} {r.get("acc.missed_roots", "-"):>7} {r.get("acc.wrong_roots", "-"):>6}')
PY
