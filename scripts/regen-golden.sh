#!/usr/bin/env bash
# Regenerates the golden images of tests/golden/ from the cpu path: each poster scene and the
# secondary-ray examples at 320x180 as EXR (what the golden test compares against) and as a
# PNG preview for eyes. Look at the PNGs before committing them: a golden is only as good as
# the picture is right.
#
# With --emitted it rewrites instead the programs of tests/golden/emitted/ (what
# tests/codegen/emitted_source_test.cpp holds plain scenes' programs to): only for a change to
# the marcher or the printer that is meant to change every program; read the diff.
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

if [[ "${1:-}" == "--emitted" ]]; then
  for file in tests/golden/emitted/*.txt; do
    # <scene stem>.<path>.<policy>.txt; the scene is looked up under scenes/.
    IFS=. read -r stem path policy _ <<<"$(basename "$file")"
    scene="$(ls scenes/*/"$stem".toml | head -n 1)"
    "$isotrace" check "$scene" --emit "$path" --specialize "$policy" >"$file"
    echo "regen-golden: $file"
  done
  exit 0
fi

size=320x180
for scene in poster/three-spheres poster/torus poster/blobby examples/mirror-torus \
             examples/glass-blobby; do
  name="$(basename "$scene")"
  for ext in exr png; do
    "$isotrace" render "scenes/$scene.toml" --path cpu --size "$size" \
      -o "tests/golden/$name.$ext"
  done
  echo "regen-golden: tests/golden/$name.exr (+ .png)"
done
