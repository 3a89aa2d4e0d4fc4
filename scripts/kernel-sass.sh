#!/usr/bin/env bash
# The issue ceiling of each scene's CUDA kernel, from its SASS (scripts/sass-mix.py says what
# that is): the poster and heavy scenes, emitted by `isotrace check --emit cuda`, compiled for
# ARCH by nvcc with NVRTC's options for each math mode (cuda_path/nvrtc_compiler.cpp,
# nvrtc_options), disassembled by cuobjdump. No GPU needed; cuobjdump and nvdisasm come with the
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
  "$iso" check "$scene" --emit cuda >"$tmp/k.cu"
  for math in precise fmad fast; do
    case $math in
      precise) flags=(--fmad=false --prec-div=true --prec-sqrt=true --ftz=false) ;;
      fmad) flags=() ;;
      fast) flags=(--use_fast_math) ;;
    esac
    nvcc -arch="$arch" -cubin -std=c++17 -I. "${flags[@]}" -o "$tmp/k.cubin" "$tmp/k.cu"
    cuobjdump -sass "$tmp/k.cubin" >"$tmp/k.sass"
    python3 scripts/sass-mix.py "$tmp/k.sass" "$name $math"
  done
done
