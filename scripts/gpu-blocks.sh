#!/usr/bin/env bash
# On the GPU host, from the repository root with bundle/ beside it (docs/gpu-host.md): does a
# larger thread block (cuda, --cuda-block) or work group (glsl-compute, --gl-workgroup) lift the
# launch floor of the light scenes? At 8 x 8 an empty kernel over a 1080p grid (32 400 blocks)
# takes about 25 us on an H100, more than the arithmetic of three-spheres (docs/design.md "The
# floor table"). One bench per shape in BLOCKS: cuda and glsl-compute with that shape, the
# poster and heavy scenes in --channels display at SIZES, 20 frames after 5, cuda of the same
# shape the baseline (a block changes which threads share a warp, never a pixel:
# CudaPathOnGpu.EveryThreadBlockRendersTheSameFrame).
# Prints per scene and shape: each path's median GPU ms, its empty kernel, the lanes busy in
# that shape's warps and the share of the lockstep floor; cuda's registers and occupancy.
# CSVs and logs go to $OUT/blocks.tgz.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-blocks-out}"
res="$(mktemp -d)"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${BLOCKS_FRAMES:-20}"
sizes="${BLOCKS_SIZES:-1920x1080}"
blocks="${BLOCKS:-8x8 16x8 16x16 32x8 32x16 32x32}"
mkdir -p "$out"
scenes=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml
        scenes/heavy/chmutov-50.toml scenes/heavy/ripples-8.toml scenes/heavy/blobby-75.toml)
for b in $blocks; do
  timeout "${BLOCKS_TIMEOUT:-60}" "$iso" bench "${scenes[@]}" --paths cuda,glsl-compute \
    --cuda-block "$b" --gl-workgroup "$b" --channels display --sizes "$sizes" --no-accuracy \
    --baseline "${BLOCKS_BASELINE:-cuda}" --warmup 5 --frames "$frames" --quiet -o "$res/block-$b" \
    >"$res/block-$b.log" 2>&1 || { echo "block $b: exit $?"; tail -n 3 "$res/block-$b.log"; }
  tar czf "$out/blocks.tgz" -C "$res" .  # what was measured survives a lease that runs out
done
python3 - "$res" $blocks <<'PY' | tee "$res/blocks.txt"
import csv, pathlib, sys
res, blocks = pathlib.Path(sys.argv[1]), sys.argv[2:]
def num(r, k):
    try: return float(r.get(k, "") or "nan")
    except ValueError: return float("nan")
print(f'{"scene":14} {"size":10} {"block":6} {"cuda ms":>8} {"empty":>7} {"busy%":>5} {"%lk":>5} '
      f'{"gc ms":>8} {"empty":>7} {"busy%":>5} {"%lk":>5} {"cu/gc":>6} {"regs":>4} occupancy')
rows = {}
for b in blocks:
    try:
        for r in csv.DictReader(open(res / f"block-{b}.csv")):
            rows.setdefault((r["scene"], r["width"] + "x" + r["height"]), {})[(b, r["path"])] = r
    except OSError:
        print(f"block {b}: no CSV (see block-{b}.log)")
for (scene, size), by in rows.items():
    for b in blocks:
        c, g = by.get((b, "cuda"), {}), by.get((b, "glsl-compute"), {})
        if not c and not g:
            continue
        print(f'{scene:14} {size:10} {b:6} {num(c, "gpu_p50_ms"):8.4f} {num(c, "empty_kernel_ms"):7.4f} '
              f'{100 * num(c, "lane_efficiency"):5.1f} {num(c, "percent_of_lockstep_floor"):5.1f} '
              f'{num(g, "gpu_p50_ms"):8.4f} {num(g, "empty_kernel_ms"):7.4f} '
              f'{100 * num(g, "lane_efficiency"):5.1f} {num(g, "percent_of_lockstep_floor"):5.1f} '
              f'{num(c, "gpu_p50_ms") / num(g, "gpu_p50_ms"):6.2f} {c.get("registers", "-") or "-":>4} '
              f'{c.get("occupancy", "-") or "-"}')
PY
tar czf "$out/blocks.tgz" -C "$res" .
