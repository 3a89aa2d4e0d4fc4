#!/usr/bin/env bash
# Regenerates the golden images of tests/golden/ from the cpu path: each poster scene at
# 320x180 as EXR (what the golden test compares against) and as a PNG preview for eyes.
# Look at the PNGs before committing them: a golden is only as good as the picture is right.
#
#   scripts/regen-golden.sh            # uses build/default
#   ISOTRACE_BUILD=build/mine scripts/regen-golden.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

build="${ISOTRACE_BUILD:-build/default}"
isotrace="$build/compare/isotrace"
if [[ ! -x "$isotrace" ]]; then
  echo "regen-golden: $isotrace not found; build it first (cmake --build $build --target isotrace)" >&2
  exit 1
fi

size=320x180
for scene in three-spheres torus blobby; do
  for ext in exr png; do
    "$isotrace" render "scenes/poster/$scene.toml" --path cpu --size "$size" \
      -o "tests/golden/$scene.$ext"
  done
  echo "regen-golden: tests/golden/$scene.exr (+ .png)"
done
