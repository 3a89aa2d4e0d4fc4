#!/usr/bin/env bash
# specialize: GLSL against CUDA under both specialisation policies, runtime data and constants
#
# The GLSL-against-CUDA figure under both specialisation policies (docs/design.md
# "Specialisation"):
#   1. `isotrace bench` of the poster scenes at 1920x1080 and 3840x2160: cuda (precise and
#      fast-math) and glsl-compute, once with --specialize runtime, once with constants; every
#      row diffed against cuda of the same policy (hit mismatches, |dZ|), no reference (a 4K
#      reference on the host's CPU takes minutes a scene).
#   2. `isotrace compare scenes/default.toml` with every path under each policy (report.json
#      says which ran).
# Prints the table: per scene and size, each policy's median GPU ms of cuda precise, cuda
# fast-math and glsl-compute, and glsl-compute / cuda in each math mode. Logs and CSVs go to
# $OUT.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.." || exit 2
out="${OUT:-$PWD/gpu-out/specialize}"
res="$out"
iso="${ISOTRACE:-bundle/isotrace}"
frames="${GPU_SPECIALIZE_FRAMES:-200}"
mkdir -p "$out"
scenes=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml)

nvidia-smi --query-gpu=name,driver_version,clocks.sm,clocks.mem --format=csv >"$res/device.txt" 2>&1
cat "$res/device.txt"
for policy in runtime constants; do
  timeout 240 "$iso" bench "${scenes[@]}" --paths cuda,glsl-compute --baseline cuda \
    --sizes 1920x1080 3840x2160 --warmup 10 --frames "$frames" --no-accuracy \
    --specialize "$policy" -o "$res/bench-$policy-precise" >"$res/bench-$policy-precise.log" 2>&1 ||
    tail -n 5 "$res/bench-$policy-precise.log"
  timeout 240 "$iso" bench "${scenes[@]}" --paths cuda --baseline cuda --fast-math \
    --sizes 1920x1080 3840x2160 --warmup 10 --frames "$frames" --no-accuracy \
    --specialize "$policy" -o "$res/bench-$policy-fast" >"$res/bench-$policy-fast.log" 2>&1 ||
    tail -n 5 "$res/bench-$policy-fast.log"
done
for policy in runtime constants; do
  timeout 120 "$iso" compare scenes/default.toml --paths all --no-accuracy --specialize "$policy" \
    -o "$res/compare-$policy" >"$res/compare-$policy.log" 2>&1
  echo "--- compare, default scene, --specialize $policy"
  tail -n 12 "$res/compare-$policy.log"
  grep -o '"specialize": "[a-z]*"' "$res/compare-$policy/report.json" | sort | uniq -c
done

python3 - "$res" <<'PY' | tee "$res/table.txt"
import csv, os, sys
res = sys.argv[1]
t = {}
for policy in ("runtime", "constants"):
    for mode in ("precise", "fast"):
        path = os.path.join(res, f"bench-{policy}-{mode}.csv")
        if not os.path.exists(path):
            continue
        for r in csv.DictReader(open(path)):
            key = (r["scene"], f'{r["width"]}x{r["height"]}', policy)
            name = r["path"] + ("-fast" if mode == "fast" else "")
            t.setdefault(key, {})[name] = (r["gpu_p50_ms"], r.get("hit_mismatches", ""), r["error"])
def ms(row, name):
    v = row.get(name, ("", "", ""))[0]
    return float(v) if v else None
print(f'{"scene":14} {"size":10} {"policy":10} {"cuda":>9} {"cuda fast":>10} {"glsl-comp":>10} {"gc/cuda":>8} {"gc/fast":>8} {"gc mism":>8}')
for key in sorted(t):
    row = t[key]
    c, f, g = ms(row, "cuda"), ms(row, "cuda-fast"), ms(row, "glsl-compute")
    ratio = lambda a, b: f"{a / b:.2f}" if a and b else "-"
    fmt = lambda v: f"{v:.4f}" if v else "-"
    mism = row.get("glsl-compute", ("", "", ""))[1]
    print(f"{key[0]:14} {key[1]:10} {key[2]:10} {fmt(c):>9} {fmt(f):>10} {fmt(g):>10} {ratio(g, c):>8} {ratio(g, f):>8} {mism:>8}")
PY
