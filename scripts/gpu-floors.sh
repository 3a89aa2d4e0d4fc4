#!/usr/bin/env bash
# On the GPU host, from the repository root with bundle/ beside it (docs/gpu-host.md): the floor
# of issue 16 against the measured frame times. The poster's three scenes and the heavy ones
# (scenes/heavy/) at 1920x1080 and 3840x2160, each in its own configuration, on cuda (precise,
# then --fast-math), glsl-compute and glsl, without the reference (times only). Prints, per
# scene and size: the floor and which peak binds it (FP32, SFU or bytes; the card's peaks read
# from the device), each path's median GPU ms and the share of the floor it reaches, cuda over
# glsl-compute in both math modes, the back-to-back per-frame time and the empty-kernel
# overhead, and the cuda kernel's registers and occupancy from ptxas; then the frame-time
# coefficient of variation over 1000 frames (poster scenes, 1920x1080, cuda and glsl-compute).
# CSV, JSON, Markdown and logs go to $OUT/floors.tgz.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-floors-out}"
res="$(mktemp -d)"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${GPU_FLOORS_FRAMES:-20}"
sizes="${GPU_FLOORS_SIZES:-1920x1080,3840x2160}"
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm,clocks.max.mem --format=csv,noheader \
  >"$res/device.txt" 2>&1
scenes=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml
        scenes/heavy/chmutov-50.toml scenes/heavy/blobby-75.toml scenes/heavy/ripples-8.toml)
timeout "${GPU_FLOORS_TIMEOUT:-330}" "$iso" bench "${scenes[@]}" --paths cuda,glsl-compute,glsl \
  --sizes "$sizes" --no-accuracy --warmup 5 --frames "$frames" --quiet -o "$res/floors" \
  >"$res/floors.log" 2>&1 || tail -n 5 "$res/floors.log"
timeout "${GPU_FLOORS_TIMEOUT:-200}" "$iso" bench "${scenes[@]}" --paths cuda --fast-math \
  --sizes "$sizes" --no-accuracy --warmup 5 --frames "$frames" --quiet -o "$res/floors-fast" \
  >"$res/floors-fast.log" 2>&1 || tail -n 5 "$res/floors-fast.log"
# Frame-time stability (issue 16's target: coefficient of variation at most 2 % over 1000
# frames): the poster scenes at 1920x1080, 1000 frames each on cuda and glsl-compute.
timeout "${GPU_FLOORS_COV_TIMEOUT:-150}" "$iso" bench scenes/poster/three-spheres.toml \
  scenes/poster/torus.toml scenes/poster/blobby.toml --paths cuda,glsl-compute --sizes 1920x1080 \
  --no-accuracy --warmup 20 --frames "${GPU_FLOORS_COV_FRAMES:-1000}" --quiet -o "$res/cov" \
  >"$res/cov.log" 2>&1 || tail -n 5 "$res/cov.log"
tar czf "$out/floors.tgz" -C "$res" .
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
tar czf "$out/floors.tgz" -C "$res" .
python3 - "$res/floors.csv" "$res/floors-fast.csv" "$res/device.txt" <<'PY' | tee "$res/table.txt"
import csv, sys
def rows(path):
    try:
        return list(csv.DictReader(open(path)))
    except OSError:
        return []
precise, fast = rows(sys.argv[1]), rows(sys.argv[2])
if not precise:
    sys.exit("no floors.csv: the bench did not finish (see floors.log)")
print("device:", open(sys.argv[3]).read().strip())
peaks = next((r for r in precise if r.get("peak_fp32_tops")), None)
if peaks:
    print(f'peaks: {peaks["peak_fp32_tops"]} T FP32/s, {peaks["peak_sfu_tops"]} T SFU/s, {peaks["peak_gb_s"]} GB/s')
else:
    print("peaks n/a:", precise[0].get("floor_na", "?"))
def num(r, k):
    try: return float(r.get(k, "") or "nan")
    except (ValueError, AttributeError): return float("nan")
key = lambda r: (r["scene"], r["width"] + "x" + r["height"])
table = {}
for r in precise: table.setdefault(key(r), {})[r["path"]] = r
for r in fast: table.setdefault(key(r), {})["cuda-fast"] = r
paths = ["cuda", "cuda-fast", "glsl-compute", "glsl"]
print(f'{"scene":14} {"size":10} {"floor ms":>9} {"binds":5} ' +
      " ".join(f'{p + " ms":>15} {"%":>5}' for p in paths) +
      f' {"cuda/gc":>7} {"fast/gc":>7} {"b2b cuda":>8} {"b2b gc":>8} {"empty cu":>8} {"empty gc":>8} {"regs":>4} {"occupancy":18}')
for (scene, size), by_path in table.items():
    ref = by_path.get("cuda") or next(iter(by_path.values()))
    line = f'{scene:14} {size:10} {num(ref, "floor_ms"):9.4f} {ref.get("floor_binds", "-") or "-":5} '
    for p in paths:
        r = by_path.get(p, {})
        line += f'{num(r, "gpu_p50_ms"):15.4f} {num(r, "percent_of_floor"):5.1f} '
    gc = num(by_path.get("glsl-compute", {}), "gpu_p50_ms")
    line += f'{num(by_path.get("cuda", {}), "gpu_p50_ms") / gc:7.2f} {num(by_path.get("cuda-fast", {}), "gpu_p50_ms") / gc:7.2f} '
    line += f'{num(by_path.get("cuda", {}), "back_to_back_ms"):8.4f} {num(by_path.get("glsl-compute", {}), "back_to_back_ms"):8.4f} '
    line += f'{num(by_path.get("cuda", {}), "empty_kernel_ms"):8.4f} {num(by_path.get("glsl-compute", {}), "empty_kernel_ms"):8.4f} '
    c = by_path.get("cuda", {})
    line += f'{c.get("registers", "-") or "-":>4} {c.get("occupancy", "-") or "-":18}'
    print(line)
PY
tar czf "$out/floors.tgz" -C "$res" .
