#!/usr/bin/env bash
# On the GPU host, from the repository root with bundle/ unpacked and the bundle of the commit
# before the hold kernel carried as .carry/bundle-base.tar.xz (docs/gpu-host.md): what queueing
# each timed cuda frame behind the hold kernel does to its time (docs/design.md "Floors",
# "Frame times"), both bundles in one lease:
#   cov     the poster scenes, 1920x1080, display, cuda and glsl-compute, 1000 frames after 20:
#           mean, standard deviation and coefficient of variation of the GPU time
#   frames  every poster and heavy scene, the same set, 20 frames after 5: median GPU ms
#           beside the back-to-back and empty-kernel figures
# Prints both tables; CSVs and logs go to $OUT/hold.tgz.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-hold-out}"
res="$(mktemp -d)"
mkdir -p "$out"
base_dir="$(mktemp -d)"
[[ -f .carry/bundle-base.tar.xz ]] && tar -xJf .carry/bundle-base.tar.xz -C "$base_dir"
export ISOTRACE_CACHE_DIR="$(mktemp -d)"
poster=(scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml)
heavy=(scenes/heavy/chmutov-50.toml scenes/heavy/ripples-8.toml scenes/heavy/blobby-75.toml)
bench() {  # $1 name, $2 the isotrace, $3 frames, then scenes and bench arguments
  local name=$1 iso=$2 frames=$3
  shift 3
  [[ -x "$iso" ]] || { echo "$name: no $iso" >"$res/$name.log"; return; }
  timeout "${GPU_HOLD_TIMEOUT:-90}" "$iso" bench "$@" --no-accuracy --baseline cuda --warmup 20 \
    --frames "$frames" --quiet --sizes 1920x1080 --channels display -o "$res/$name" \
    >"$res/$name.log" 2>&1 || tail -n 5 "$res/$name.log"
  tar czf "$out/hold.tgz" -C "$res" .  # what was measured survives a lease that runs out
}
for side in new base; do
  iso=bundle/isotrace
  [[ $side == base ]] && iso="$base_dir/bundle/isotrace"
  bench "$side-cov" "$iso" 1000 "${poster[@]}" --paths cuda,glsl-compute
  bench "$side-frames" "$iso" 20 "${poster[@]}" "${heavy[@]}" --paths cuda
done
# Rows of some runs came back without ptxas's registers (session 10's floors): what the host's
# NVRTC writes, fresh and from the cache, for one kernel, and the logs the cache kept.
check_cache="$(mktemp -d)"
for pass in fresh cached; do
  ISOTRACE_CACHE_DIR="$check_cache" bundle/isotrace check scenes/poster/torus.toml \
    --cubin "$res/torus.cubin" >"$res/check-$pass.txt" 2>&1
  grep -E "^(ptxas|cubin)" "$res/check-$pass.txt"
done
rm -f "$res/torus.cubin"
mkdir -p "$res/ptxas-logs"
cp "$ISOTRACE_CACHE_DIR"/*.ptxas.txt "$res/ptxas-logs/" 2>/dev/null
ls "$ISOTRACE_CACHE_DIR" | sed -n '1,40p' >"$res/cache-listing.txt"
python3 - "$res" <<'PY' | tee "$res/table.txt"
import csv, pathlib, sys
res = pathlib.Path(sys.argv[1])
def rows(name):
    try:
        return {(r["scene"], r["path"]): r for r in csv.DictReader(open(res / f"{name}.csv"))}
    except OSError:
        return {}
def num(r, key):
    try:
        return float(r[key])
    except (KeyError, TypeError, ValueError):
        return float("nan")
print("1000 frames, 1920x1080 display: GPU mean ms / CoV % (base: before the hold; new: with it)")
print("| scene | path | base mean | base CoV % | new mean | new CoV % |")
print("| --- | --- | ---: | ---: | ---: | ---: |")
base, new = rows("base-cov"), rows("new-cov")
for key in sorted(set(base) | set(new)):
    b, n = base.get(key, {}), new.get(key, {})
    cells = []
    for r in (b, n):
        mean, std = num(r, "gpu_mean_ms"), num(r, "gpu_std_ms")
        cells += [f"{mean:.4f}", f"{100 * std / mean:.2f}"]
    print(f"| {key[0]} | {key[1]} | " + " | ".join(cells) + " |")
print("\n20 frames, cuda: GPU p50 ms, back-to-back ms a frame, empty kernel ms")
print("| scene | base p50 | base b2b | base empty | new p50 | new b2b | new empty |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
base, new = rows("base-frames"), rows("new-frames")
for key in sorted(set(base) | set(new)):
    cells = []
    for r in (base.get(key, {}), new.get(key, {})):
        cells += [f'{num(r, k):.4f}' for k in ("gpu_p50_ms", "back_to_back_ms", "empty_kernel_ms")]
    print(f"| {key[0]} | " + " | ".join(cells) + " |")
PY
tar czf "$out/hold.tgz" -C "$res" .
