#!/usr/bin/env bash
# secondary: frame times and agreement of the secondary-ray examples on every GPU path, 1080p
#
# For each example scene with secondary rays (scenes/examples/mirror-torus, glass-blobby) at
# 1920x1080, `isotrace compare` on every GPU path (cuda, glsl-compute, glsl; --no-accuracy: the
# cpu path and the reference take minutes at that size) with --samples 1 and --samples 4, and
# once more for cuda with --fast-math. Each run's JSON summary gives per path the median GPU and
# wall milliseconds and per pair of paths the hit-mask mismatches and colour PSNR, which say
# whether the paths still agree at that size.
# Prints one table last: scene, samples, path, median GPU ms, median wall ms, and the hit
# mismatches and PSNR of that path against cuda. Logs and JSON go to $OUT.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/secondary}"
res="$out"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${GPU_SECONDARY_FRAMES:-30}"
mkdir -p "$out"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >"$res/device.txt" 2>&1
cat "$res/device.txt"
for scene in mirror-torus glass-blobby; do
  for samples in 1 4; do
    for math in precise fast; do
      name="$scene-s$samples-$math"
      if [[ "$math" == fast ]]; then flags=(--paths cuda --fast-math); else flags=(--paths "cuda,glsl-compute,glsl"); fi
      timeout "${GPU_SECONDARY_TIMEOUT:-150}" "$iso" compare "scenes/examples/$scene.toml" "${flags[@]}" \
        --size 1920x1080 --samples "$samples" --warmup 3 --frames "$frames" --no-accuracy --quiet \
        --json -o "$res/$name" >"$res/$name.json" 2>"$res/$name.log" ||
        { echo "$name failed:"; tail -n 5 "$res/$name.log"; }
    done
  done
done
python3 - "$res" <<'PY' | tee "$res/table.txt"
import json, os, sys
res = sys.argv[1]
print(f'{"scene":13} {"samples":>7} {"path":18} {"gpu p50 ms":>10} {"wall p50 ms":>11} {"mism vs cuda":>12} {"PSNR vs cuda":>12}')
for scene in ("mirror-torus", "glass-blobby"):
    for samples in (1, 4):
        for math in ("precise", "fast"):
            path = os.path.join(res, f"{scene}-s{samples}-{math}.json")
            try:
                j = json.load(open(path))
            except (OSError, ValueError):
                print(f"{scene:13} {samples:>7} {'(' + math + ': no result, see the log)':18}")
                continue
            pairs = {(p["a"], p["b"]): p for p in j.get("pairs", [])}
            for p in j.get("paths", []):
                label = p["label"] + (" fast-math" if math == "fast" else "")
                pair = pairs.get(("cuda", p["label"])) or pairs.get((p["label"], "cuda"))
                gpu = p.get("gpu_p50_ms")
                gpu = f"{gpu:.3f}" if isinstance(gpu, (int, float)) else "n/a"
                mism = str(pair["hit_mismatches"]) if pair else "-"
                psnr = pair["psnr_db"] if pair else "-"
                psnr = f"{psnr:.1f}" if isinstance(psnr, (int, float)) else str(psnr)
                print(f'{scene:13} {samples:>7} {label:18} {gpu:>10} {p["wall_p50_ms"]:11.3f} {mism:>12} {psnr:>12}')
PY
