#!/usr/bin/env bash
# The issue ceiling of each scene's CUDA kernel, from its SASS (scripts/sass-mix.py says what
# that is): the poster and heavy scenes, compiled for ARCH in each math mode by the cuda path's
# own NVRTC call (`isotrace check --cubin`, which prints the options it passed), disassembled by
# cuobjdump. No GPU needed; cuobjdump and nvdisasm come with the
# CUDA toolkit on the GPU host, and here from PyPI (nvidia-cuda-cuobjdump, nvidia-cuda-nvdisasm:
# put their nvidia/cu13/bin on PATH) where the toolkit lacks them.
#   usage: scripts/kernel-sass.sh [ISOTRACE] [ARCH]   (defaults: build/default, sm_90)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
iso="${1:-build/default/compare/isotrace}"
arch="${2:-sm_90}"
command -v cuobjdump >/dev/null && command -v nvdisasm >/dev/null ||
  { echo "kernel-sass: cuobjdump and nvdisasm are needed on PATH (see the comment above)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
for scene in scenes/poster/three-spheres.toml scenes/poster/torus.toml scenes/poster/blobby.toml \
  scenes/heavy/chmutov-50.toml scenes/heavy/ripples-8.toml scenes/heavy/blobby-75.toml; do
  name="$(basename "$scene" .toml)"
  for math in precise fmad fast; do
    "$iso" check "$scene" --cubin "$tmp/k.cubin" --arch "$arch" --cuda-math "$math" | sed -n 2p
    cuobjdump -sass "$tmp/k.cubin" >"$tmp/k.sass"
    python3 scripts/sass-mix.py "$tmp/k.sass" "$name $math"
  done
done
