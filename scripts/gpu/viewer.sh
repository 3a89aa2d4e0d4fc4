#!/usr/bin/env bash
# viewer: `isotrace view` on the poster scenes by every window route and offscreen, screenshots
#
# Runs the viewer by every route the host allows and prints what ran. The GPU host has no
# display, so the window routes go through an Xvfb of our own packing (with Mesa, which Xvfb's
# GLX extension needs):
#
#   glx-nvidia   a GLFW window, GLX through NVIDIA's vendor library (__GLX_VENDOR_LIBRARY_NAME)
#   egl-window   a GLFW window, its context through EGL (--gl-api egl)
#   glx-mesa     a GLFW window, GLX through Mesa (llvmpipe: the window works, the GPU is not used)
#   offscreen    no window: an EGL pbuffer on the headless NVIDIA device (--offscreen)
#
# Each run is a screenshot run (--screenshot --frames N), bounded by `timeout`. In $OUT:
# viewer.log (every run's output, Xvfb's log, the summary) and shots/ (every screenshot).
#
# Needs, in the repository root: the bundle (bundle/, or .carry/bundle.tar.xz from
# `scripts/make-bundle.sh --carry`) and .xpack/xslim.tar.xz (scripts/pack-xvfb.sh, from
# Debian 12's packages); glvnd's libraries unpacked (scripts/gpu.sh does both).
#   VIEW_FRAMES=N, VIEW_WINDOW=WxH: a smaller trial elsewhere (default 60 frames, 1920x1080)
set -uo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${OUT:-$root/gpu-out/viewer}"
mkdir -p "$out/shots"
log="$out/viewer.log"
: >"$log"
say() { echo "viewer: $*" | tee -a "$log"; }

cd "$root" || exit 2
[[ -x bundle/isotrace ]] || tar -xJf .carry/bundle.tar.xz || { say "no bundle"; exit 1; }
x=/tmp/xslim
[[ -x $x/bin/Xvfb ]] || tar -C /tmp -xJf .xpack/xslim.tar.xz || { say "no Xvfb pack"; exit 1; }

# Xvfb runs xkbcomp from its built-in folder (/usr/bin) and reads the xkb data from
# /usr/share/X11/xkb: one link each where the host has none (nothing else is put into /).
[[ -e /usr/bin/xkbcomp ]] || ln -s "$x/bin/xkbcomp" /usr/bin/xkbcomp
[[ -e /usr/share/X11/xkb ]] || { mkdir -p /usr/share/X11 && ln -s "$x/share/X11/xkb" /usr/share/X11/xkb; }
export LIBGL_DRIVERS_PATH="$x/lib/dri"

display=:99
LD_LIBRARY_PATH="$x/lib" "$x/bin/Xvfb" "$display" -screen 0 1920x1080x24 +extension GLX -nolisten tcp \
  >/tmp/xvfb.log 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null' EXIT
for _ in $(seq 50); do [[ -e /tmp/.X11-unix/X99 ]] && break; sleep 0.1; done
if kill -0 $xvfb 2>/dev/null; then say "Xvfb $display up"; else say "Xvfb did not start:"; tee -a "$log" </tmp/xvfb.log; fi

scenes=(torus blobby three-spheres)
frames="${VIEW_FRAMES:-60}"
window="${VIEW_WINDOW:-1920x1080}"
declare -A result
run_view() {  # route, scene, extra flags...
  local route="$1" scene="$2"
  shift 2
  local png="$out/shots/$route-$scene.png" run_log=/tmp/viewer-run.log
  local start=$SECONDS
  timeout 120 ./bundle/isotrace view "scenes/poster/$scene.toml" --window "$window" \
    --screenshot "$png" "$@" >"$run_log" 2>&1
  local rc=$?
  {
    echo
    echo "=== $route / $scene: isotrace view scenes/poster/$scene.toml $*"
    cat "$run_log"
    echo "exit $rc after $((SECONDS - start)) s"
  } >>"$log"
  if ((rc == 0)) && [[ -s "$png" ]]; then
    # "left: glsl on RENDERER (fragment shader ...)", "right: PATH on DEVICE (ROUTE): ..."
    local renderer right
    renderer="$(sed -n 's/^left: glsl on \(.*\) (fragment shader.*/\1/p' "$run_log" | head -n1)"
    right="$(sed -n 's/^right: \([a-z-]*\) on .*) (\([^:]*\)).*/\1, \2/p;t;s/^right: \([a-z-]*\) on .* (\([^:]*\)).*/\1, \2/p' "$run_log" | head -n1 | cut -c1-60)"
    result[$route/$scene]="ran: glsl on ${renderer:-?} | right: ${right:-?}"
  else
    result[$route/$scene]="failed (exit $rc): $(grep -m1 -iE 'error|fail|cannot' "$run_log" | cut -c1-110)"
  fi
}

# The window routes: DISPLAY set, the GLX vendor chosen by hand; X client libraries GLFW opens
# at run time (libXrandr, libX11-xcb) come from the pack.
for scene in "${scenes[@]}"; do
  DISPLAY=$display __GLX_VENDOR_LIBRARY_NAME=nvidia LD_LIBRARY_PATH="$x/lib" run_view glx-nvidia "$scene" --frames "$frames"
done
for scene in "${scenes[@]}"; do
  DISPLAY=$display LD_LIBRARY_PATH="$x/lib" run_view egl-window "$scene" --gl-api egl --frames "$frames"
done
DISPLAY=$display __GLX_VENDOR_LIBRARY_NAME=mesa LD_LIBRARY_PATH="$x/lib" run_view glx-mesa torus --frames 4
# No display at all.
for scene in "${scenes[@]}"; do
  DISPLAY="" run_view offscreen "$scene" --offscreen --frames "$frames"
done
DISPLAY="" run_view offscreen-difference torus --offscreen --mode difference --frames 10
DISPLAY="" run_view offscreen-hitmask blobby --offscreen --mode hit-mask --frames 10

# What each run drew into, and the two sides, from the log.
{
  echo
  echo "=== summary (nvidia-smi: $(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null))"
  printf '%-21s %-14s %s\n' route scene result
  for key in $(printf '%s\n' "${!result[@]}" | sort); do
    printf '%-21s %-14s %s\n' "${key%%/*}" "${key#*/}" "${result[$key]}"
  done
  echo
  grep -E '^(=== |drawn into:|left:|right:|  host copy|  cuda unavailable|exit )' "$log" | grep -v '^=== summary'
} >/tmp/viewer-summary.txt
{
  echo
  echo "=== Xvfb's own log"
  cat /tmp/xvfb.log
  cat /tmp/viewer-summary.txt
} >>"$log"

cat /tmp/viewer-summary.txt
# Exit status: 1 when a route that uses the GPU failed on a scene.
rc=0
for key in "${!result[@]}"; do
  [[ "$key" == glx-mesa/* || "${result[$key]}" != failed* ]] || rc=1
done
exit $rc
