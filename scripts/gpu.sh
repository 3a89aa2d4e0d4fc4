#!/usr/bin/env bash
# The GPU measurements, in one command on the GPU host: the named stages one after another,
# each under its share of one time bound, each stage's output packed as it ends, so that a run
# cut off at its bound still has every stage that finished (docs/gpu-host.md).
#
#   scripts/gpu.sh --list                 each stage with a line on what it measures
#   scripts/gpu.sh [options] [STAGE...]   default: tests robust specialize
#
# Run from the repository root of the GPU host's copy, with the bundle (scripts/make-bundle.sh)
# unpacked in bundle/ or packed as .carry/bundle.tar.xz, and glvnd's .debs in .gl/ where the
# host lacks libEGL and libOpenGL (docs/gpu-host.md). Each stage is scripts/gpu/STAGE.sh, which
# also runs alone (`bash scripts/gpu/floors.sh`, its files in $OUT or ./gpu-out/STAGE).
#
# options: --folders   leave each stage's files in $OUT/STAGE/ instead of packing $OUT/STAGE.tgz
#          --list      the stages, then exit
# environment:
#   OUT                   where the results go (default ./gpu-out)
#   GPU_SECONDS           the bound of the whole run in seconds (default 560)
#   STAGE_SECONDS_<name>  one stage's share (default: an even split of what is left)
#   GPU_TAIL              lines of each stage's output printed as it ends (default 25)
# Each stage's output is printed (its last lines) as it ends, and the list of stages last: how
# long each ran and its exit status. A stage that fails or is cut off does not stop the run.
# Exit status: 0 when every stage ran and exited 0, else 1 (2 for a usage error).
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.." || exit 2

# The order --list prints and a sensible order to run them in; a stage is any scripts/gpu/*.sh.
order=(tests quick frametimes robust specialize measure accuracy floors blocks precision secondary
  refiners profile viewer)
describe() { sed -n '2s/^# [a-z0-9-]*: //p' "scripts/gpu/$1.sh"; }
list() {
  local known=" ${order[*]} " name
  for name in "${order[@]}"; do [[ -f "scripts/gpu/$name.sh" ]] && printf '%-11s %s\n' "$name" "$(describe "$name")"; done
  for f in scripts/gpu/*.sh; do
    name="$(basename "$f" .sh)"
    [[ "$known" == *" $name "* ]] || printf '%-11s %s\n' "$name" "$(describe "$name")"
  done
}

folders=0
stages=()
while (($#)); do
  case "$1" in
    --list) list; exit 0 ;;
    --folders) folders=1; shift ;;
    -h | --help) sed -n '2,/^set -uo/p' "$0" | sed '$d'; exit 0 ;;
    -*) echo "gpu.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) stages+=("$1"); shift ;;
  esac
done
((${#stages[@]})) || stages=(tests robust specialize)
for name in "${stages[@]}"; do
  [[ -f "scripts/gpu/$name.sh" ]] || { echo "gpu.sh: no stage '$name'; the stages:" >&2; list >&2; exit 2; }
done

out="${OUT:-$PWD/gpu-out}"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
deadline=$((SECONDS + ${GPU_SECONDS:-560}))

# Set-up: glvnd's dispatch libraries where the host lacks them, and the bundle.
if [[ -d .gl ]] && compgen -G '.gl/*.deb' >/dev/null; then
  for f in .gl/*.deb; do dpkg -x "$f" /; done
  ldconfig
fi
if [[ ! -x bundle/isotrace && -f .carry/bundle.tar.xz ]]; then tar -xJf .carry/bundle.tar.xz; fi
[[ -x bundle/isotrace ]] || echo "gpu.sh: no bundle/ and no .carry/bundle.tar.xz: the stages will fail" >&2
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm,clocks.max.mem --format=csv,noheader |
  tee "$out/device.txt"

summary=()
failed=()
for i in "${!stages[@]}"; do
  name="${stages[$i]}"
  left=$((deadline - SECONDS))
  remaining=$((${#stages[@]} - i))
  share_var="STAGE_SECONDS_$name"
  share="${!share_var:-$((left / remaining))}"
  ((share > left)) && share=$left
  if ((share < 20)); then
    summary+=("$name: not run (${left} s left)")
    failed+=("$name")
    continue
  fi
  if ((folders)); then
    stage_out="$out/$name"
    rm -rf "$stage_out"
    mkdir -p "$stage_out"
  else
    stage_out="$(mktemp -d)"
  fi
  echo "=== $name (at most $share s)"
  start=$SECONDS
  OUT="$stage_out" timeout --kill-after=10 "$share" bash "scripts/gpu/$name.sh" \
    >"$stage_out/stdout.txt" 2>&1
  rc=$?
  tail -n "${GPU_TAIL:-25}" "$stage_out/stdout.txt"
  # The EXR images (full float, every channel) stay out of the archive: the PNGs beside them
  # show the same frames at a fraction of the size.
  if ((!folders)); then
    tar czf "$out/$name.tgz" --exclude='*.exr' -C "$stage_out" .
    rm -rf "$stage_out"
  fi
  note=""
  ((rc == 124 || rc == 137)) && note=" (cut off at its bound)"
  summary+=("$name: $((SECONDS - start)) s, exit $rc$note")
  ((rc == 0)) || failed+=("$name")
done
echo "=== stages"
printf '%s\n' "${summary[@]}"
if ((${#failed[@]})); then
  echo "failed or not run: ${failed[*]}"
  exit 1
fi
