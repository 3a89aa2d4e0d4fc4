#!/usr/bin/env bash
# The Pareto figures of docs/pareto/ (speed against error): for each poster scene, `isotrace pareto` over
# every interval test x bisection | ridders x five steps, every error from the certified reference.
#   <scene>.svg, <scene>.csv   frame time (median ms) against wrong pixels
#   <scene>-dt.svg             frame time against |dt| median on the correct hits
#   <scene>-evals.svg          evaluations per pixel against wrong pixels (device-independent)
#   <scene>-refiners.svg/.csv  the Taylor test x every refiner: evaluations per pixel against
#                              |dt| median (the refiners' own figure: with every test it would be
#                              35 curves, and the refiner is what moves |dt|)
# Usage: scripts/pareto-figures.sh [ISOTRACE] [PATHS] [SIZE] [OUT]
#   defaults: build/default/compare/isotrace, cpu, 160x90, docs/pareto
# On the GPU host: scripts/pareto-figures.sh bundle/isotrace cuda 1920x1080 out/pareto-cuda
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
iso="${1:-build/default/compare/isotrace}"
paths="${2:-cpu}"
size="${3:-160x90}"
out="${4:-docs/pareto}"
frames="${PARETO_FRAMES:-41}"
steps="0.05,0.1,0.2,0.4,0.8"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

figure() {  # $1 scene, $2 name suffix, then isotrace pareto flags
  local scene=$1 suffix=$2
  shift 2
  "$iso" pareto "scenes/poster/$scene.toml" --paths "$paths" --steps "$steps" --size "$size" \
    --warmup 3 --frames "$frames" -o "$work/$scene$suffix" "$@" >"$work/$scene$suffix.log" 2>&1 ||
    { cat "$work/$scene$suffix.log"; exit 1; }
  cp "$work/$scene$suffix/pareto.svg" "$out/$scene$suffix.svg"
  echo "$out/$scene$suffix.svg"
}

two="--refiners bisection,ridders"
for scene in three-spheres torus blobby; do
  figure "$scene" "" --metric wrong_pixels $two
  cp "$work/$scene/pareto.csv" "$out/$scene.csv"
  figure "$scene" -dt --metric dt_median $two
  # The spheres are solved in closed form: no evaluations, no evaluation axis, no refiner.
  [[ $scene == three-spheres ]] && continue
  figure "$scene" -evals --metric wrong_pixels --cost evals $two
  figure "$scene" -refiners --tests taylor --metric dt_median --cost evals
  cp "$work/$scene-refiners/pareto.csv" "$out/$scene-refiners.csv"
done
echo "-> $out"
