#!/usr/bin/env bash
# On the GPU host, from the repository root with .carry/bundle.tar.xz and .gl/ carried
# (docs/gpu-host.md): a session's whole GPU run in one device call, stage after stage, under
# one deadline, so that a lease that runs out still returns every stage that finished.
#
#   scripts/gpu-session.sh [STAGE...]      default: tests robust specialize
#
# Stages (each a script of its own; this one only orders them, limits them and packs them):
#   tests       bundle/gpu-run.sh: the gpu-labelled tests and compute-sanitizer memcheck
#   robust      scripts/gpu-robust-tests.sh: bench --poster with every interval test (methods.md)
#   specialize  scripts/gpu-specialize.sh: runtime against constants (design.md "Specialisation")
#   any NAME    scripts/gpu-NAME.sh, where it exists (precision, floors, secondary, refiners)
#
# GPU_SESSION_SECONDS (default 560) is the whole budget; each stage gets its share
# (STAGE_SECONDS_<name>, else an even split of what is left) and is cut off by `timeout`.
# Each stage's log and $OUT files are packed as $OUT/<stage>.tgz (the device tool returns at most
# eight files); the table of each stage is printed as it ends, and the stage list last.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
out="${OUT:-$PWD/gpu-session-out}"
mkdir -p "$out"
deadline=$((SECONDS + ${GPU_SESSION_SECONDS:-560}))
stages=("$@")
((${#stages[@]})) || stages=(tests robust specialize)

# Set-up: glvnd's dispatch libraries (the host lacks them) and the bundle.
if [[ -d .gl ]]; then for f in .gl/*.deb; do dpkg -x "$f" /; done; ldconfig; fi
[[ -x bundle/isotrace ]] || tar -xJf .carry/bundle.tar.xz
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm,clocks.max.mem --format=csv,noheader |
  tee "$out/device.txt"

summary=()
for i in "${!stages[@]}"; do
  name="${stages[$i]}"
  stage_out="$(mktemp -d)"
  case "$name" in
    tests) script=bundle/gpu-run.sh cmd=(bundle/gpu-run.sh --out "$stage_out") ;;
    robust) script=scripts/gpu-robust-tests.sh cmd=(bash "$script") ;;
    *) script="scripts/gpu-$name.sh" cmd=(bash "$script") ;;
  esac
  if [[ ! -f "$script" ]]; then summary+=("$name: no script $script"); continue; fi
  left=$((deadline - SECONDS))
  remaining=$((${#stages[@]} - i))
  share_var="STAGE_SECONDS_$name"
  share="${!share_var:-$((left / remaining))}"
  ((share > left)) && share=$left
  if ((share < 20)); then summary+=("$name: not run (${left} s left)"); continue; fi
  echo "=== $name (at most $share s)"
  start=$SECONDS
  OUT="$stage_out" timeout --kill-after=10 "$share" "${cmd[@]}" >"$stage_out/stdout.txt" 2>&1
  rc=$?
  tail -n "${GPU_SESSION_TAIL:-25}" "$stage_out/stdout.txt"
  tar czf "$out/$name.tgz" --exclude='*.exr' -C "$stage_out" .
  summary+=("$name: $((SECONDS - start)) s, exit $rc")
done
echo "=== stages"
printf '%s\n' "${summary[@]}"
