#!/usr/bin/env bash
# Packs Xvfb, xkbcomp, the xkb data and Mesa's software GL (the DRI driver Xvfb's GLX extension
# loads, with LLVM) from Debian 12's packages into .xpack/xslim.tar.xz (about 50 MB), for the
# viewer stage (scripts/gpu/viewer.sh) on a GPU host that has no X server. Unpacked there into
# /tmp/xslim and used through LD_LIBRARY_PATH and LIBGL_DRIVERS_PATH: nothing of it goes into /.
# usage: scripts/pack-xvfb.sh   (needs apt-get and network; takes about 3 minutes on 2 cores)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
debs="$root/.xvfb"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT

# What Xvfb and Mesa's swrast driver need beyond glibc, libstdc++ and what an Ubuntu 24.04 host
# has in its base (zlib, zstd, lzma, libsystemd, libgcrypt, libselinux, ...); glvnd's libGL
# comes from the .gl debs (the device README).
packages=(xvfb x11-xkb-utils xkb-data libxfont2 libfontenc1 libpixman-1-0 libxau6 libxdmcp6
  libunwind8 libxkbfile1 libxshmfence1 libgl1-mesa-dri libglx-mesa0 libllvm15 libglapi-mesa
  libz3-4 libdrm2 libsensors5 libxcb-dri3-0 libxcb-glx0 libxcb-dri2-0 libxcb-present0
  libxcb-sync1 libxcb-xfixes0 libxcb-randr0 libxcb-shm0 libx11-xcb1 libxml2 libicu72 libedit2
  libelf1 libdrm-amdgpu1 libdrm-nouveau2 libdrm-radeon1 libdrm-intel1 libpciaccess0 libxfixes3
  libxxf86vm1 libx11-6 libx11-data libxcb1 libxext6 libfreetype6 libpng16-16 libbrotli1
  libxrender1 libxrandr2)
mkdir -p "$debs"
(cd "$debs" && apt-get download "${packages[@]}")
for f in "$debs"/*.deb; do dpkg -x "$f" "$stage/root"; done

x="$stage/xslim"
mkdir -p "$x/bin" "$x/lib/dri" "$x/share"
cp -a "$stage/root/usr/bin/Xvfb" "$stage/root/usr/bin/xkbcomp" "$x/bin/"
cp -a "$stage/root/usr/lib/x86_64-linux-gnu/"*.so* "$x/lib/"
cp -a "$stage/root/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so" "$x/lib/dri/"
cp -a "$stage/root/usr/share/X11" "$x/share/"
mkdir -p "$root/.xpack"
tar -C "$stage" -cf - xslim | xz -9 -T2 >"$root/.xpack/xslim.tar.xz"
echo "pack-xvfb: $(du -h "$root/.xpack/xslim.tar.xz" | cut -f1) in .xpack/xslim.tar.xz"
