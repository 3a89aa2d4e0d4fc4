#!/usr/bin/env bash
# precision: float against double, the cuda math modes, large coordinates, with the error columns
#
# The arithmetic figures, each row with the reference's error columns:
#   1. float against double (--precisions float,double) at 1920x1080 on cuda (fmad),
#      glsl-compute and glsl, the poster scenes (taylor + ridders, their own step), timed as
#      every GPU row is, each row with the reference's error; the GLSL paths in double where
#      GLSL has the scene (blobby's sin is refused: listed under "refused" in the log and below
#      the table);
#   2. cuda in the other math modes (--cuda-math precise, fast), float; with
#      GPU_PRECISION_FULL=1 also fast in double (the same double arithmetic as fmad) and the cpu
#      path in double, one frame (its error columns only);
#   3. the large-coordinate hard cases (far-object at 1e4, far-object-1e6, far-camera at 1e5) at
#      640x360 on cuda and glsl-compute, in the surfaces' own frames (the default) and with
#      --frame global (every surface in the world's frame), in float and in double.
# Prints one table last: scene, path, cuda math, precision, frame, GPU p50 ms, evaluations per
# pixel, missed and wrong roots, |dt| median and p99 against the reference. Logs, CSVs and JSON
# go to $OUT. About 4 minutes (9 with GPU_PRECISION_FULL=1), most of it the host's reference
# renders. GPU_PRECISION_PARTS picks among 1-3 ("double modes far", the default).
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/precision}"
res="$out"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${GPU_PRECISION_FRAMES:-20}"
limit="${GPU_PRECISION_TIMEOUT:-150}"
parts=" ${GPU_PRECISION_PARTS:-double modes far} "
want() { [[ "$parts" == *" $1 "* ]]; }
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >"$res/device.txt" 2>&1
poster=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml)
far=(scenes/hard/far-object.toml scenes/hard/far-object-1e6.toml scenes/hard/far-camera.toml)

run() {  # $1 name, then isotrace bench arguments
  local name=$1
  shift
  timeout "$limit" "$iso" bench "$@" -o "$res/$name" >"$res/$name.log" 2>&1 ||
    { echo "$name: bench failed or timed out:"; tail -n 3 "$res/$name.log"; }
}

# Each run certifies its reference at 1920x1080 on the host (about 20 s a scene on 16 cores),
# so the runs are few: fmad (the default) in float and double on every GPU path in one run,
# then cuda alone in precise and in fast, float only (fast leaves double arithmetic as fmad's,
# so its double rows would repeat fmad's; GPU_PRECISION_FULL=1 runs them anyway, and the cpu
# path in double at this size).
want double && run poster-double-fmad "${poster[@]}" --paths cuda,glsl-compute,glsl --baseline cuda \
  --cuda-math fmad --precisions float,double --tests taylor --refiners ridders \
  --sizes 1920x1080 --warmup 5 --frames "$frames"
want modes && for math in precise fast; do
  run "poster-cuda-$math" "${poster[@]}" --paths cuda --baseline cuda --cuda-math "$math" \
    --tests taylor --refiners ridders --sizes 1920x1080 --warmup 5 --frames "$frames"
done
if want modes && [[ "${GPU_PRECISION_FULL:-0}" == 1 ]]; then
  run poster-double-fast "${poster[@]}" --paths cuda --baseline cuda --cuda-math fast \
    --precisions float,double --tests taylor --refiners ridders --sizes 1920x1080 --warmup 5 \
    --frames "$frames"
  run poster-cpu-double "${poster[@]}" --paths cpu --baseline cpu --precision double \
    --tests taylor --refiners ridders --sizes 1920x1080 --warmup 0 --frames 1
fi
want far && for frame in local global; do
  run "far-$frame" "${far[@]}" --paths cuda,glsl-compute --baseline cuda --frame "$frame" \
    --precisions float,double --tests taylor --refiners ridders --sizes 640x360 --warmup 5 \
    --frames "$frames"
done

python3 - "$res" <<'PY' | tee "$res/table.txt"
import csv, glob, os, sys
rows = []
for f in sorted(glob.glob(os.path.join(sys.argv[1], "*.csv"))):
    rows += list(csv.DictReader(open(f)))
if not rows:
    sys.exit("no CSV: every bench failed (see the logs)")
def num(r, k):
    try: return float(r.get(k, "") or "nan")
    except ValueError: return float("nan")
print(open(os.path.join(sys.argv[1], "device.txt")).read().strip())
print(f'{"scene":15} {"path":13} {"cuda math":12} {"prec":6} {"frame":6} {"gpu p50 ms":>10} '
      f'{"evals/px":>8} {"missed":>6} {"wrong":>6} {"dt p50":>9} {"dt p99":>9}')
for r in rows:
    print(f'{r["scene"]:15} {r["path"]:13} {r.get("cuda_math", "") or "-":12} '
          f'{r.get("precision", "") or "-":6} {r.get("frame", "") or "-":6} '
          f'{num(r, "gpu_p50_ms"):10.3f} {num(r, "evals_per_pixel"):8.1f} '
          f'{r.get("acc.missed_roots", "-"):>6} {r.get("acc.wrong_roots", "-"):>6} '
          f'{num(r, "acc.dt.median"):9.2e} {num(r, "acc.dt.p99"):9.2e}')
refused = set()
for log in sorted(glob.glob(os.path.join(sys.argv[1], "*.log"))):
    refused.update(l.strip() for l in open(log, errors="replace") if " left out: " in l)
for line in sorted(refused):
    print("refused:", line)
PY
