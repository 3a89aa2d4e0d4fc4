#!/usr/bin/env bash
# glsl-compute's frame time against cuda's, per work-group shape and per split-stack depth: each
# a frame-time table of glsl-compute on the poster scenes, with cuda in every row as the
# reference for the time and the picture (hit mismatches against it):
#   shapes    each work-group shape in WORKGROUP_SHAPES (--gl-workgroup) at 1920x1080
#   depths    the taylor test on three-spheres and the torus with max_split set to each of
#             SPLIT_DEPTHS (the split stack holds max_split + 1 entries), at 1920x1080 and
#             320x180: does the time follow the stack's size, and is it a per-dispatch cost?
# $OUT gets workgroups.txt (the tables) and workgroups.tgz (every CSV and log).
# usage (on the GPU host, bundle/ unpacked): bash scripts/gpu-workgroups.sh
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-workgroups-out}"
mkdir -p "$out"
res="$(mktemp -d)"
frames="${WORKGROUP_FRAMES:-60}"
shapes="${WORKGROUP_SHAPES:-8x8 16x8 32x4 16x16 32x8 8x4}"
depths="${SPLIT_DEPTHS:-0 2 4 6 10 16}"
poster=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml)

bench() {  # tag, binary, then bench's arguments
  local tag="$1" bin="$2"
  shift 2
  timeout 150 "$bin" bench --paths cuda,glsl-compute --baseline cuda --warmup 5 \
    --frames "$frames" --no-accuracy "$@" -o "$res/$tag" >"$res/$tag.log" 2>&1 ||
    echo "$tag: exit $? (see $tag.log)"
}

table() {  # title, then tags: per tag, "glsl-compute ms | cuda ms / hit mismatches"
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

# --- shapes ---
tags=()
for g in $shapes; do
  bench "$g" bundle/isotrace "${poster[@]}" --tests sign taylor --sizes 1920x1080 --gl-workgroup "$g"
  tags+=("$g")
done
table "work-group shapes, 1920x1080" "${tags[@]}" | tee "$out/workgroups.txt"

# --- depths: the same scenes with [march] max_split = N ---
tags=()
for n in $depths; do
  scenes=()
  for s in three-spheres torus; do
    sed "s/^\[march\]$/[march]\nmax_split = $n/" "scenes/poster/$s.toml" >"$res/$s.toml"
    mkdir -p "$res/depth-$n"
    mv "$res/$s.toml" "$res/depth-$n/$s.toml"
    scenes+=("$res/depth-$n/$s.toml")
  done
  bench "split-$n" bundle/isotrace "${scenes[@]}" --tests taylor --sizes 1920x1080 320x180
  tags+=("split-$n")
done
table "split-stack depth (max_split), taylor" "${tags[@]}" | tee -a "$out/workgroups.txt"
tar -czf "$out/workgroups.tgz" -C "$res" .
