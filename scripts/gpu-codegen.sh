#!/usr/bin/env bash
# On the GPU host, from the repository root with bundle/ unpacked and the bundle of the commit
# before this stop's code-generation changes carried as .carry/bundle-base.tar.xz
# (docs/gpu-host.md): the same benches on both, so that what the change did is measured on one
# card in one lease. The changes (docs/design.md "Instruction order", "Out-of-line libm"):
#   order   every generated program in an order that keeps few values live (both languages)
#   libm    --cuda-libm outline (now the default): one out-of-line copy of each large precise
#           elementary function (sin, cos, tan, sincos, pow, atan2)
# Every poster and heavy scene (GPU_CODEGEN_SCENES), 1920x1080, display channels, their own test
# and refiner:
#   base    fmad, fast and glsl-compute on the base bundle (which inlined every function)
#   new     fmad (outline, the default), fmad with --cuda-libm inline, fast and glsl-compute
#   occ     --cuda-occupancy (docs/design.md "Occupancy"): blobby-75 at 16 and 24 warps an SM
#           (168 registers hold 12), every scene at 48, in fmad and fast
# Prints per scene the median GPU ms of each, the registers and warps of each cuda kernel and
# the share of the floor; CSVs and logs go to $OUT/codegen.tgz.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-codegen-out}"
res="$(mktemp -d)"
mkdir -p "$out"
base_dir="$(mktemp -d)"
if [[ -f .carry/bundle-base.tar.xz ]]; then
  tar -xJf .carry/bundle-base.tar.xz -C "$base_dir"
else
  echo "gpu-codegen: no .carry/bundle-base.tar.xz: the base rows are left out" >&2
fi
frames="${GPU_CODEGEN_FRAMES:-20}"
read -r -a scenes <<<"${GPU_CODEGEN_SCENES:-scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml scenes/heavy/chmutov-50.toml scenes/heavy/ripples-8.toml scenes/heavy/blobby-75.toml}"
export ISOTRACE_CACHE_DIR="$(mktemp -d)"
bench() {  # $1 name, $2 the isotrace, then bench arguments; the scenes are bench_scenes'
  local name=$1 iso=$2
  shift 2
  [[ -x "$iso" ]] || { echo "$name: no $iso" >"$res/$name.log"; return; }
  timeout "${GPU_CODEGEN_TIMEOUT:-90}" "$iso" bench "${bench_scenes[@]}" --no-accuracy --baseline cuda \
    --warmup 5 --frames "$frames" --quiet --sizes 1920x1080 --channels display \
    -o "$res/$name" "$@" >"$res/$name.log" 2>&1 || tail -n 5 "$res/$name.log"
  tar czf "$out/codegen.tgz" -C "$res" .  # what was measured survives a lease that runs out
}
base="$base_dir/bundle/isotrace"
new=bundle/isotrace
bench_scenes=("${scenes[@]}")
bench new-fmad "$new" --paths cuda,glsl-compute
bench new-inline "$new" --paths cuda --cuda-libm inline
bench new-fast "$new" --paths cuda --cuda-math fast
for math in fmad fast; do
  bench_scenes=(scenes/heavy/blobby-75.toml)
  for warps in 16 24; do bench "occ$warps-$math" "$new" --paths cuda --cuda-math $math --cuda-occupancy $warps; done
  bench_scenes=("${scenes[@]}")
  bench "occ48-$math" "$new" --paths cuda --cuda-math $math --cuda-occupancy 48
done
bench base-fmad "$base" --paths cuda,glsl-compute
bench base-fast "$base" --paths cuda --cuda-math fast
python3 - "$res" <<'PY' | tee "$res/table.txt"
import csv, pathlib, sys
res = pathlib.Path(sys.argv[1])
cols = [("base-fmad", "cuda", "base fmad"), ("new-fmad", "cuda", "fmad (outline)"),
        ("new-inline", "cuda", "fmad inline"), ("base-fast", "cuda", "base fast"),
        ("new-fast", "cuda", "fast"), ("base-fmad", "glsl-compute", "base gc"),
        ("new-fmad", "glsl-compute", "gc")]
occupancy = [(f"occ{w}-{m}", "cuda", f"{m} occ {w}") for m in ("fmad", "fast") for w in (16, 24, 48)]
cells = {}
for name, path, label in cols + occupancy:
    try:
        for r in csv.DictReader(open(res / f"{name}.csv")):
            if r["path"] == path:
                cells[(r["scene"], label)] = r
    except OSError:
        pass
scenes = sorted({s for s, _ in cells})
if not scenes:
    sys.exit("no codegen CSV: no bench finished (see the logs)")
def table(columns):
    print("| scene | floor ms | " + " | ".join(l for _, _, l in columns) + " |")
    print("| --- | ---: | " + " | ".join("---:" for _ in columns) + " |")
    for s in scenes:
        floor = next((r.get("floor_ms", "") for (sc, _), r in cells.items() if sc == s), "")
        out = []
        for _, path, label in columns:
            r = cells.get((s, label))
            if not r or not r.get("gpu_p50_ms"):
                out.append("-" if not r else "err")
                continue
            text = f'{float(r["gpu_p50_ms"]):.4g}'
            if r.get("registers"):
                text += f' ({r["registers"]} / {r.get("occupancy", "?")})'
            if r.get("spill_bytes", "0") not in ("", "0"):
                text += f' spills {r["spill_bytes"]}'
            if r.get("percent_of_floor"):
                text += f'; {float(r["percent_of_floor"]):.0f} %'
            out.append(text)
        print(f"| {s} | {floor} | " + " | ".join(out) + " |")
print("GPU p50 ms (registers / warps of 64; % of floor), 1920x1080 display")
table(cols)
print("\n--cuda-occupancy: the same, each kernel asked for that many warps an SM")
table([c for c in cols if c[2] in ("fmad (outline)", "fast")] + occupancy)
PY
tar czf "$out/codegen.tgz" -C "$res" .
