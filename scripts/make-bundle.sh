#!/usr/bin/env bash
# Builds isotrace here (Release) and packs one folder that runs on a bare Ubuntu 24.04 GPU host
# with CUDA 13 and the NVIDIA driver, from any directory (docs/design.md "GPU runs"):
#
#   bundle/isotrace          the CLI (a wrapper that sets up the library path, then bin/isotrace)
#   bundle/gpu-tests.sh      runs the gpu-labelled tests and compute-sanitizer, prints a table
#                            (scripts/gpu/tests.sh: the tests stage of scripts/gpu.sh)
#   bundle/bin/              isotrace and the test binaries holding gpu-labelled tests
#   bundle/lib/              every shared library those need that such a host lacks
#   bundle/gpu-tests.txt     the gpu-labelled tests, one per line: name, binary, arguments
#   bundle/scenes/           the scene files (the tests and `isotrace bench` read them)
#   bundle/MANIFEST.txt      what was packed, from where
#
# usage: scripts/make-bundle.sh [--out DIR] [--build DIR] [--jobs N] [--with-nvrtc] [--carry]
#   --carry: also pack the bundle as .carry/bundle.tar.xz (about 5 MB against the raw folder's
#            26 MB), for a GPU host that gets a copy of the repository with .carry/ (and .gl/,
#            and .xpack/ for the viewer stage): scripts/gpu.sh unpacks it there.
#
# The bundle must stay under 60 MB: it travels to the GPU host inside that copy, which holds
# 64 MiB at most.
#
# Which libraries travel, and why:
# - Not glibc (libc, libm, libpthread, libdl, librt, ld-linux): a binary must use the host's.
# - Not libstdc++ / libgcc_s: Ubuntu 24.04's (GCC 14, GLIBCXX_3.4.33) are newer than Debian 12's
#   (GCC 12, GLIBCXX_3.4.30) and backward compatible, so the host's serve our binaries; an older
#   copy in lib/ would shadow the host's for every library loaded into the process, including
#   the driver's, which may need the newer symbols. The script checks the versions we need.
# - Not the driver's own (libcuda, libnvidia-*): they must match the kernel module.
# - glvnd's libEGL.so.1, libOpenGL.so.0 and libGLdispatch.so.0 always: the GPU hosts lack them
#   (docs/platform-notes.md "The GPU hosts"), and the NVIDIA EGL vendor library needs them to be found.
# - Not libnvrtc (109 MB, over the 60 MB limit): the host has CUDA 13 (docs/platform-notes.md "Where CUDA comes from"), and the
#   wrapper finds it ($CUDA_HOME, /usr/local/cuda*, ldconfig, pip's nvidia/cu13). --with-nvrtc
#   packs xz-compressed copies of libnvrtc and libnvrtc-builtins (about 32 MB) that the wrapper
#   unpacks into the user's cache only where no host copy is found.
#   libnvrtc-builtins needs no path at all: the cuda path loads it from libnvrtc's own folder
#   (docs/platform-notes.md "NVRTC").
# - OSMesa is not linked (shader_path opens it at run time), so Mesa and LLVM stay behind; on the
#   GPU host the glsl paths use EGL.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/bundle"
build="$root/build/bundle"
jobs=2
with_nvrtc=0
carry=0
limit_bytes=$((60 * 1000 * 1000))

while (($#)); do
  case "$1" in
    --out) out="$(realpath -m "$2")"; shift 2 ;;
    --build) build="$(realpath -m "$2")"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --with-nvrtc) with_nvrtc=1; shift ;;
    --carry) carry=1; shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    *) echo "make-bundle: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$out" in
  "$root" | / | "$HOME") echo "make-bundle: refusing to use '$out' as the bundle folder" >&2; exit 2 ;;
esac
command -v patchelf >/dev/null || { echo "make-bundle: patchelf missing (bash scripts/setup.sh)" >&2; exit 1; }
say() { echo "make-bundle: $*"; }

# --- 1. Build: the CLI and every test binary that holds gpu-labelled tests ---
say "configuring $build (Release)"
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
mapfile -t gpu_targets < <(grep -hoE 'isotrace_add_gtest\([[:space:]]*[A-Za-z0-9_]+[[:space:]]+LABEL[[:space:]]+gpu' \
  "$root"/tests/*/CMakeLists.txt | sed -E 's/isotrace_add_gtest\([[:space:]]*([A-Za-z0-9_]+).*/\1/' | sort -u)
known_targets="$(cmake --build "$build" --target help 2>/dev/null | sed -E 's/^([^:]+):.*/\1/')"
targets=()
for t in isotrace "${gpu_targets[@]}"; do
  if grep -qx "$t" <<<"$known_targets"; then targets+=("$t"); else say "no target $t in this build, skipped"; fi
done
say "building ${targets[*]} (-j$jobs)"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

# --- 2. The gpu-labelled tests, as CTest knows them (gtest_discover_tests ran at build time) ---
rm -rf "$out"
mkdir -p "$out/bin" "$out/lib"
ctest --test-dir "$build" -L gpu --show-only=json-v1 >"$out/.tests.json"
python3 - "$out/.tests.json" "$out/gpu-tests.txt" <<'PY'
import json, os, sys
tests = json.load(open(sys.argv[1])).get("tests", [])
with open(sys.argv[2], "w") as out:
    out.write("# name<TAB>binary<TAB>arguments...: the gpu-labelled tests (run by gpu-tests.sh)\n")
    for t in tests:
        cmd = t.get("command") or []
        if not cmd:
            continue
        # gtest_discover_tests appends "  # GetParam() = ..." to parameterised names.
        name = t["name"].split("  # ")[0]
        out.write("\t".join([name, os.path.basename(cmd[0])] + cmd[1:]) + "\n")
print(f"make-bundle: {len(tests)} gpu-labelled tests")
PY
rm -f "$out/.tests.json"

# --- 3. Binaries ---
binaries=()
for t in "${targets[@]}"; do
  # The built ELF file of that name: a build folder may also hold an earlier bundle (a wrapper
  # script of the same name, and old copies in its bin/, beside its MANIFEST.txt).
  f=""
  while read -r candidate; do
    [[ -e "$(dirname "$(dirname "$candidate")")/MANIFEST.txt" ]] && continue
    if readelf -h "$candidate" >/dev/null 2>&1; then f="$candidate"; break; fi
  done < <(find "$build" -type f -name "$t" -perm -u+x -not -path '*/CMakeFiles/*')
  [[ -n "$f" ]] || { echo "make-bundle: built target $t not found under $build" >&2; exit 1; }
  cp "$f" "$out/bin/"
  binaries+=("$out/bin/$t")
done
# Host symbols only: device code lives in CUBINs compiled at run time (with -lineinfo).
strip --strip-unneeded "${binaries[@]}"

# --- 4. Libraries: what ldd resolves, less what the host must provide itself ---
excluded='^(linux-vdso\.so|linux-gate\.so|ld-linux.*|libc\.so|libm\.so|libpthread\.so|libdl\.so|librt\.so|libutil\.so|libresolv\.so|libstdc\+\+\.so|libgcc_s\.so|libcuda\.so|libnvidia-.*|libnvrtc.*)'
manifest="$out/MANIFEST.txt"
{
  echo "isotrace GPU bundle, built $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(. /etc/os-release && echo "$PRETTY_NAME")"
  echo "binaries: ${targets[*]}"
  echo "libraries (lib/NAME <- build machine's file):"
} >"$manifest"
copy_lib() {  # NEEDED-name, resolved path
  [[ -e "$out/lib/$1" ]] && return 0
  cp -L "$2" "$out/lib/$1"
  echo "  $1 <- $(readlink -f "$2")" >>"$manifest"
}
missing=0
for f in "${binaries[@]}"; do
  while read -r name arrow path _; do
    [[ "$arrow" == "=>" ]] || continue
    [[ "$name" =~ $excluded ]] && continue
    if [[ "$path" == "not" ]]; then
      echo "make-bundle: $(basename "$f") needs $name, which is not found here" >&2
      missing=1
      continue
    fi
    copy_lib "$name" "$path"
  done < <(ldd "$f")
done
((missing == 0)) || exit 1
gl_dir=/usr/lib/x86_64-linux-gnu
for name in libEGL.so.1 libOpenGL.so.0 libGLdispatch.so.0; do
  [[ -e "$gl_dir/$name" ]] || { echo "make-bundle: $gl_dir/$name missing (libegl1, libopengl0)" >&2; exit 1; }
  copy_lib "$name" "$gl_dir/$name"
done
chmod u+w "$out"/lib/*
strip --strip-unneeded "$out"/lib/* 2>/dev/null || true

if ((with_nvrtc)); then
  nvrtc="$(ldd "$out/bin/isotrace" | awk '$1 == "libnvrtc.so.13" {print $3}')"
  [[ -n "$nvrtc" ]] || nvrtc=/usr/local/cuda/lib64/libnvrtc.so.13
  nvrtc_dir="$(dirname "$(readlink -f "$nvrtc")")"
  mkdir -p "$out/lib/nvrtc"
  say "compressing libnvrtc (takes a few minutes on 2 cores)"
  for f in "$nvrtc_dir"/libnvrtc.so.13 "$nvrtc_dir"/libnvrtc-builtins.so.13.*; do
    [[ "$f" == *.alt.* ]] && continue
    xz -T"$jobs" -6 -c "$(readlink -f "$f")" >"$out/lib/nvrtc/$(basename "$f").xz"
    echo "  nvrtc/$(basename "$f").xz <- $(readlink -f "$f")" >>"$manifest"
  done
fi

# RUNPATH: binaries look in ../lib first, then where CUDA installs libnvrtc; the libraries in
# lib/ look beside themselves (RUNPATH is not inherited by a library's own dependencies).
patchelf --set-rpath '$ORIGIN/../lib:/usr/local/cuda/lib64:/usr/local/cuda-13.0/lib64' "${binaries[@]}"
for f in "$out"/lib/*.so*; do [[ -f "$f" ]] && patchelf --set-rpath '$ORIGIN' "$f"; done

# The host's glibc and libstdc++ serve everything packed: say what they must offer.
need_glibc="$(objdump -T "${binaries[@]}" "$out"/lib/*.so* 2>/dev/null | grep -oE 'GLIBC_[0-9.]+' | sort -Vu | tail -n1)"
need_cxx="$(objdump -T "${binaries[@]}" "$out"/lib/*.so* 2>/dev/null | grep -oE 'GLIBCXX_[0-9.]+' | sort -Vu | tail -n1)"
echo "host must provide: ${need_glibc:-GLIBC (none)} (Ubuntu 24.04: GLIBC_2.39), ${need_cxx:-GLIBCXX (none)} (Ubuntu 24.04: GLIBCXX_3.4.33)" >>"$manifest"
if [[ -n "$need_glibc" ]] && [[ "$(printf '%s\n' "$need_glibc" GLIBC_2.39 | sort -V | tail -n1)" != GLIBC_2.39 ]]; then
  echo "make-bundle: packed files need $need_glibc, newer than Ubuntu 24.04's GLIBC_2.39" >&2; exit 1
fi
if [[ -n "$need_cxx" ]] && [[ "$(printf '%s\n' "$need_cxx" GLIBCXX_3.4.33 | sort -V | tail -n1)" != GLIBCXX_3.4.33 ]]; then
  echo "make-bundle: packed files need $need_cxx, newer than Ubuntu 24.04's GLIBCXX_3.4.33" >&2; exit 1
fi

# --- 5. Data, wrappers, runner ---
cp -r "$root/scenes" "$out/scenes"
cp "$root/scripts/gpu/tests.sh" "$out/gpu-tests.sh"
cat >"$out/env.sh" <<'SH'
# Sourced by the bundle's wrappers: puts the packed libraries and the host's NVRTC on the
# library path and points the tests at the bundle's scenes/.
isotrace_bundle="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
isotrace_find_nvrtc() {
  local d
  for d in "${CUDA_HOME:-}" "${CUDA_PATH:-}" /usr/local/cuda /usr/local/cuda-13.0 /usr/local/cuda-13; do
    [[ -n "$d" ]] || continue
    [[ -e "$d/lib64/libnvrtc.so.13" ]] && { echo "$d/lib64"; return 0; }
    [[ -e "$d/lib/libnvrtc.so.13" ]] && { echo "$d/lib"; return 0; }
  done
  d="$(ldconfig -p 2>/dev/null | awk '$1 == "libnvrtc.so.13" {print $NF; exit}')"
  [[ -n "$d" ]] && { dirname "$d"; return 0; }
  d="$(python3 -c 'import nvidia, os; print(next(p for p in (os.path.join(q, "cu13", "lib") for q in nvidia.__path__) if os.path.exists(os.path.join(p, "libnvrtc.so.13"))))' 2>/dev/null)"
  [[ -n "$d" ]] && { echo "$d"; return 0; }
  # Last resort: the compressed copies packed with --with-nvrtc, unpacked once into the cache.
  if [[ -d "$isotrace_bundle/lib/nvrtc" ]]; then
    d="${XDG_CACHE_HOME:-$HOME/.cache}/isotrace/nvrtc-13"
    mkdir -p "$d" || return 1
    local f
    for f in "$isotrace_bundle"/lib/nvrtc/*.xz; do
      local target="$d/$(basename "$f" .xz)"
      [[ -e "$target" ]] || { xz -dc "$f" >"$target.tmp.$$" && mv "$target.tmp.$$" "$target"; } || return 1
    done
    echo "$d"
    return 0
  fi
  return 1
}
if isotrace_nvrtc_dir="$(isotrace_find_nvrtc)"; then
  export LD_LIBRARY_PATH="$isotrace_bundle/lib:$isotrace_nvrtc_dir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
else
  echo "isotrace bundle: libnvrtc.so.13 not found (set CUDA_HOME, or rebuild the bundle with --with-nvrtc)" >&2
  export LD_LIBRARY_PATH="$isotrace_bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
fi
export ISOTRACE_SOURCE_DIR="$isotrace_bundle"
# GLVND finds the NVIDIA EGL vendor in the standard place; some images keep it elsewhere.
if [[ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" && ! -e /usr/share/glvnd/egl_vendor.d/10_nvidia.json &&
      -e /usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json ]]; then
  export __EGL_VENDOR_LIBRARY_FILENAMES=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
fi
SH
cat >"$out/isotrace" <<'SH'
#!/usr/bin/env bash
here="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd)"
source "$here/env.sh"
exec "$here/bin/isotrace" "$@"
SH
chmod +x "$out/isotrace" "$out/gpu-tests.sh"

# --- 6. Size, and a smoke test of the packed binaries here ---
bytes="$(du -sb "$out" | awk '{print $1}')"
echo "size: $bytes bytes" >>"$manifest"
if ((bytes >= limit_bytes)); then
  echo "make-bundle: $out is $((bytes / 1000000)) MB, over the 60 MB limit" >&2
  du -sh "$out"/bin/* "$out"/lib/* | sort -h | tail -n 8 >&2
  exit 1
fi
(cd / && "$out/isotrace" --help >/dev/null) || { echo "make-bundle: the packed isotrace does not start" >&2; exit 1; }
say "$out: $((bytes / 1000000)) MB, $(ls "$out/lib" | grep -c '\.so') libraries, $(grep -vc '^#' "$out/gpu-tests.txt") gpu tests"
say "on the GPU host: $(basename "$out")/gpu-tests.sh, or scripts/gpu.sh from the repository"
if ((carry)); then
  mkdir -p "$root/.carry"
  tar -C "$(dirname "$out")" -cJf "$root/.carry/bundle.tar.xz" "$(basename "$out")"
  say "packed: .carry/bundle.tar.xz, $(du -h "$root/.carry/bundle.tar.xz" | cut -f1)"
fi
