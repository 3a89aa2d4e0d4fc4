#!/usr/bin/env bash
# floors: each scene's arithmetic floor against its measured frame times (docs/design.md "Floors")
#
# The poster's three scenes and the heavy ones (scenes/heavy/), each in its own configuration,
# without the reference (times only), in the order that matters most, each bench under its own
# limit:
#   1. --channels full at 1920x1080 on cuda, glsl-compute and glsl (every path: the README's
#      heavy-scene times);
#   2. --channels display at 1920x1080 and 3840x2160 on cuda and glsl-compute;
#   3. the same on cuda under --cuda-math fast;
#   4. --channels full at 3840x2160 on cuda and glsl-compute;
#   5. the frame-time coefficient of variation over 1000 frames (every scene, 1920x1080,
#      display, cuda and glsl-compute).
# Prints, per scene, size and channel set: the floor and which peak binds it (FP32, SFU or
# bytes; the card's peaks read from the device), the lanes busy in the cuda block's warps and
# the lockstep floor (counted_work.h), the share of the evaluations that were the test's
# samples (priced at f with df/dt under taylor), each path's median GPU ms and the share of the
# floor it reaches, the share of the lockstep floor (cuda, glsl-compute), cuda over
# glsl-compute in both math modes, the back-to-back per-frame time, the empty-kernel overhead,
# and the cuda kernel's registers and occupancy from ptxas. CSV, JSON, Markdown and logs go to
# $OUT. GPU_FLOORS_PARTS chooses the benches (default: full display fast full4k cov).
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/floors}"
res="$out"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${GPU_FLOORS_FRAMES:-20}"
sizes="${GPU_FLOORS_SIZES:-1920x1080,3840x2160}"
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm,clocks.max.mem --format=csv,noheader \
  >"$res/device.txt" 2>&1
scenes=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml
        scenes/heavy/chmutov-50.toml scenes/heavy/blobby-75.toml scenes/heavy/ripples-8.toml)
bench() {  # $1 name, $2 limit in seconds, then isotrace bench arguments
  local name=$1 limit=$2
  shift 2
  # --baseline cuda: the default baseline is cpu, whose render of every cell at 4K is minutes.
  timeout "$limit" "$iso" bench "${scenes[@]}" --no-accuracy --baseline cuda --warmup 5 \
    --frames "$frames" --quiet -o "$res/$name" "$@" >"$res/$name.log" 2>&1 ||
    tail -n 5 "$res/$name.log"
}
# GPU_FLOORS_PARTS chooses the benches (default: all, in this order).
want() { [[ " ${GPU_FLOORS_PARTS:-full display fast full4k cov} " == *" $1 "* ]]; }
want full && bench floors-full "${GPU_FLOORS_FULL_TIMEOUT:-130}" --paths cuda,glsl-compute,glsl \
  --sizes 1920x1080 --channels full
want display && bench floors-display "${GPU_FLOORS_TIMEOUT:-120}" --paths cuda,glsl-compute \
  --sizes "$sizes" --channels display
want fast && bench floors-fast "${GPU_FLOORS_FAST_TIMEOUT:-60}" --paths cuda --cuda-math fast \
  --sizes "$sizes" --channels display
# The full set at 4K on the compute paths (the fragment path's 4K frames of blobby-75 are half
# a second each: left out).
want full4k && bench floors-full-4k "${GPU_FLOORS_FULL4K_TIMEOUT:-90}" --paths cuda,glsl-compute \
  --sizes 3840x2160 --channels full
# Frame-time stability (the target: a coefficient of variation of at most 2 % over 1000
# frames): every scene at 1920x1080, 1000 frames each on cuda and glsl-compute.
want cov && { timeout "${GPU_FLOORS_COV_TIMEOUT:-90}" "$iso" bench "${scenes[@]}" \
  --paths cuda,glsl-compute --sizes 1920x1080 --channels display --no-accuracy --baseline cuda \
  --warmup 20 --frames "${GPU_FLOORS_COV_FRAMES:-1000}" --quiet -o "$res/cov" >"$res/cov.log" 2>&1 ||
  tail -n 5 "$res/cov.log"; }
python3 - "$res/cov.csv" <<'PY' | tee "$res/cov.txt"
import csv, sys
try:
    rows = list(csv.DictReader(open(sys.argv[1])))
except OSError:
    sys.exit("no cov.csv: the 1000-frame bench did not finish (see cov.log)")
print(f'{"scene":14} {"path":13} {"frames":>6} {"gpu mean ms":>11} {"gpu std ms":>10} {"CoV %":>6} {"p95/p50":>7}')
for r in rows:
    try:
        mean, std = float(r["gpu_mean_ms"]), float(r["gpu_std_ms"])
        p50, p95 = float(r["gpu_p50_ms"]), float(r["gpu_p95_ms"])
    except (KeyError, ValueError):
        print(f'{r.get("scene", "?"):14} {r.get("path", "?"):13} n/a {r.get("error", "")}')
        continue
    print(f'{r["scene"]:14} {r["path"]:13} {r["gpu_n"]:>6} {mean:11.4f} {std:10.4f} {100 * std / mean:6.2f} {p95 / p50:7.3f}')
PY
python3 - "$res" <<'PY' | tee "$res/table.txt"
import csv, pathlib, sys
res = pathlib.Path(sys.argv[1])
def rows(name):
    try:
        return list(csv.DictReader(open(res / name)))
    except OSError:
        return []
runs = {"floors-full.csv": "", "floors-full-4k.csv": "", "floors-display.csv": "",
        "floors-fast.csv": "-fast"}
every = [(r, suffix) for name, suffix in runs.items() for r in rows(name)]
if not every:
    sys.exit("no floors CSV: no bench finished (see the logs)")
print("device:", (res / "device.txt").read_text().strip())
peaks = next((r for r, _ in every if r.get("peak_fp32_tops")), None)
if peaks:
    print(f'peaks: {peaks["peak_fp32_tops"]} T FP32/s, {peaks["peak_sfu_tops"]} T SFU/s, {peaks["peak_gb_s"]} GB/s')
else:
    print("peaks n/a:", every[0][0].get("floor_na", "?"))
def num(r, k):
    try: return float(r.get(k, "") or "nan")
    except (ValueError, AttributeError): return float("nan")
table = {}
for r, suffix in every:
    key = (r["scene"], r["width"] + "x" + r["height"], r.get("channels", "full"))
    table.setdefault(key, {})[r["path"] + suffix] = r
paths = ["cuda", "cuda-fast", "glsl-compute", "glsl"]
print(f'{"scene":14} {"size":10} {"set":8} {"floor ms":>9} {"binds":5} {"samp%":>5} {"busy%":>5} {"lockstep":>9} ' +
      " ".join(f'{p + " ms":>15} {"%":>5}' for p in paths) +
      f' {"%lk cu":>6} {"%lk gc":>6} {"cuda/gc":>7} {"fast/gc":>7} {"b2b cuda":>8} {"b2b gc":>8} {"empty cu":>8} {"empty gc":>8} {"regs":>4} {"occupancy":18}')
for (scene, size, channels), by_path in sorted(table.items()):
    ref = by_path.get("cuda") or next(iter(by_path.values()))
    line = f'{scene:14} {size:10} {channels:8} {num(ref, "floor_ms"):9.4f} {ref.get("floor_binds", "-") or "-":5} '
    line += f'{100 * num(ref, "sample_share"):5.1f} {100 * num(ref, "lane_efficiency"):5.1f} {num(ref, "lockstep_floor_ms"):9.4f} '
    for p in paths:
        r = by_path.get(p, {})
        line += f'{num(r, "gpu_p50_ms"):15.4f} {num(r, "percent_of_floor"):5.1f} '
    gc = num(by_path.get("glsl-compute", {}), "gpu_p50_ms")
    line += f'{num(by_path.get("cuda", {}), "percent_of_lockstep_floor"):6.1f} {num(by_path.get("glsl-compute", {}), "percent_of_lockstep_floor"):6.1f} '
    line += f'{num(by_path.get("cuda", {}), "gpu_p50_ms") / gc:7.2f} {num(by_path.get("cuda-fast", {}), "gpu_p50_ms") / gc:7.2f} '
    line += f'{num(by_path.get("cuda", {}), "back_to_back_ms"):8.4f} {num(by_path.get("glsl-compute", {}), "back_to_back_ms"):8.4f} '
    line += f'{num(by_path.get("cuda", {}), "empty_kernel_ms"):8.4f} {num(by_path.get("glsl-compute", {}), "empty_kernel_ms"):8.4f} '
    c = by_path.get("cuda", {})
    line += f'{c.get("registers", "-") or "-":>4} {c.get("occupancy", "-") or "-":18}'
    print(line)
PY
