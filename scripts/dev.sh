#!/usr/bin/env bash
# The README's two commands. `demo`: set up, build, compare every path on the default scene.
# `test`: set up, build, run the whole test suite through CTest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

what="${1:-}"
case "$what" in
  demo | test) ;;
  *) echo "usage: scripts/dev.sh demo|test" >&2; exit 2 ;;
esac

bash scripts/setup.sh
jobs="$(nproc 2>/dev/null || echo 2)"
cmake --preset default
cmake --build --preset default -j "$jobs"

if [[ "$what" == test ]]; then
  ctest --preset default -j "$jobs"
else
  # Every path this machine can run (CPU only: cpu, glsl and glsl-compute on llvmpipe; a GPU
  # host: cuda too); the others are named with the reason. The summary ends with the report.
  ./build/default/compare/isotrace compare scenes/default.toml --paths all -o out/compare
fi
