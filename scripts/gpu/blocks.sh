#!/usr/bin/env bash
# blocks: thread-block and work-group shapes, then split-stack depths, on cuda and glsl-compute
#
# shapes   does a larger thread block (cuda, --cuda-block) or work group (glsl-compute,
#          --gl-workgroup) lift the launch floor of the light scenes? At 8 x 8 an empty kernel
#          over a 1080p grid (32 400 blocks) takes about 25 us on an H100, more than the
#          arithmetic of three-spheres (docs/design.md "The floor table"). One bench per shape
#          in BLOCKS: cuda and glsl-compute with that shape, the poster and heavy scenes in
#          --channels display at BLOCKS_SIZES, 20 frames after 5, cuda of the same shape the
#          baseline (a block changes which threads share a warp, never a pixel:
#          CudaPathOnGpu.EveryThreadBlockRendersTheSameFrame). Prints per scene and shape: each
#          path's median GPU ms, its empty kernel, the lanes busy in that shape's warps and the
#          share of the lockstep floor; cuda's registers and occupancy.
# depths   the taylor test on three-spheres and the torus with [march] max_split set to each
#          of SPLIT_DEPTHS (the split stack holds max_split + 1 entries), at 1920x1080 and
#          320x180, glsl-compute against cuda: does the time follow the stack's size, and is it
#          a per-dispatch cost?
# BLOCKS_PARTS picks the parts (default: shapes depths). CSVs, logs and the tables
# (blocks.txt, depths.txt) go to $OUT.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/blocks}"
res="$out"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${BLOCKS_FRAMES:-20}"
sizes="${BLOCKS_SIZES:-1920x1080}"
blocks="${BLOCKS:-8x8 16x8 16x16 32x8 32x16 32x32}"
parts=" ${BLOCKS_PARTS:-shapes depths} "
mkdir -p "$out"
rc=0
scenes=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml
        scenes/heavy/chmutov-50.toml scenes/heavy/ripples-8.toml scenes/heavy/blobby-75.toml)
want() { [[ "$parts" == *" $1 "* ]]; }

# --- shapes ---
want shapes && for b in $blocks; do
  timeout "${BLOCKS_TIMEOUT:-60}" "$iso" bench "${scenes[@]}" --paths cuda,glsl-compute \
    --cuda-block "$b" --gl-workgroup "$b" --channels display --sizes "$sizes" --no-accuracy \
    --baseline "${BLOCKS_BASELINE:-cuda}" --warmup 5 --frames "$frames" --quiet -o "$res/block-$b" \
    >"$res/block-$b.log" 2>&1 || { echo "block $b: exit $?"; tail -n 3 "$res/block-$b.log"; rc=1; }
done
# shellcheck disable=SC2086  # $blocks: one argument a shape
want shapes && python3 - "$res" $blocks <<'PY' | tee "$res/blocks.txt"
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

# --- depths ---
depth_frames="${SPLIT_FRAMES:-60}"
depths="${SPLIT_DEPTHS:-0 2 4 6 10 16}"
depth_bench() {  # tag, then bench's arguments
  local tag="$1"
  shift
  timeout "${SPLIT_TIMEOUT:-150}" "$iso" bench --paths cuda,glsl-compute --baseline cuda \
    --warmup 5 --frames "$depth_frames" --no-accuracy "$@" -o "$res/$tag" >"$res/$tag.log" 2>&1 ||
    { echo "$tag: exit $? (see $tag.log)"; rc=1; }
}

depth_table() {  # title, then tags: per tag, "glsl-compute ms | cuda ms / hit mismatches"
  python3 - "$res" "$@" <<'PY'
import csv, os, sys
res, title, tags = sys.argv[1], sys.argv[2], sys.argv[3:]
rows = {}
for tag in tags:
    f = os.path.join(res, tag + ".csv")
    if not os.path.exists(f):
        continue
    for r in csv.DictReader(open(f)):
        key = (r["scene"], r["test"], r["width"] + "x" + r["height"])
        cell = rows.setdefault(key, {}).setdefault(tag, {})
        cell[r["path"]] = r["gpu_p50_ms"][:6]
        if r["path"] != "cuda":
            cell["mm"] = r["hit_mismatches"] or "-"
print(f"\n{title}: GPU median ms, glsl-compute | cuda (same run) / hit mismatches")
print(f"{'scene':14} {'test':7} {'size':10} " + "  ".join(t[:20].ljust(20) for t in tags))
for (scene, test, size), v in rows.items():
    cells = []
    for t in tags:
        c = v.get(t, {})
        cells.append(f"{c.get('glsl-compute', '-')}|{c.get('cuda', '-')}/{c.get('mm', '-')}".ljust(20))
    print(f"{scene:14} {test:7} {size:10} " + "  ".join(cells))
PY
}

# The scenes with [march] max_split = N, in depth-N/ beside the results.
if want depths; then
  tags=()
  for n in $depths; do
    mkdir -p "$res/depth-$n"
    scenes=()
    for s in three-spheres torus; do
      sed "s/^\[march\]$/[march]\nmax_split = $n/" "scenes/poster/$s.toml" >"$res/depth-$n/$s.toml"
      scenes+=("$res/depth-$n/$s.toml")
    done
    depth_bench "split-$n" "${scenes[@]}" --tests taylor --sizes 1920x1080 320x180
    tags+=("split-$n")
  done
  depth_table "split-stack depth (max_split), taylor" "${tags[@]}" | tee "$res/depths.txt"
fi
exit $rc
