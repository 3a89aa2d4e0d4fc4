#!/usr/bin/env bash
# `cmake --install` into a DESTDIR, then the installed isotrace run from a folder that is
# neither the checkout nor the build: check, render and compare --paths cpu on an installed
# scene (found through share/isotrace, compare/cli/data_dir.h), and bench --poster on the
# installed poster scenes. Then the .deb from CPack: its files, and the same run from it.
#   install_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build="$1"
work="$2"
rm -rf "$work"
mkdir -p "$work/stage" "$work/elsewhere" "$work/deb"

DESTDIR="$work/stage" cmake --install "$build" --prefix /usr >"$work/install.log"
root="$work/stage/usr"
for f in bin/isotrace share/isotrace/scenes/default.toml share/isotrace/scenes/poster/torus.toml \
         share/doc/isotrace/README.md share/doc/isotrace/design.md; do
  [[ -e "$root/$f" ]] || { echo "FAIL: $f was not installed"; exit 1; }
done

run_from_elsewhere() {
  local bin="$1" tag="$2"
  (
    cd "$work/elsewhere"
    "$bin" check scenes/default.toml >"check-$tag.txt"
    grep -q "scene torus" "check-$tag.txt"
    "$bin" render scenes/poster/torus.toml --path cpu --size 64x36 -o "torus-$tag.png"
    [[ -s "torus-$tag.png" ]]
    "$bin" compare scenes/default.toml --paths cpu --size 64x36 --frames 2 --warmup 0 \
      -o "compare-$tag" >"compare-$tag.txt"
    for f in report.html report.md report.json cpu.png frame-times.svg; do
      [[ -s "compare-$tag/$f" ]] || { echo "FAIL: compare-$tag/$f missing"; exit 1; }
    done
    "$bin" bench --poster --paths cpu --sizes 32x18 --frames 1 --warmup 0 --no-accuracy \
      --tests sign --refiners bisection -o "poster-$tag" >/dev/null 2>&1
    [[ -s "poster-$tag.csv" ]]
  )
  echo "ok: $bin ran check, render, compare and bench --poster from $work/elsewhere"
}
run_from_elsewhere "$root/bin/isotrace" destdir

# The .deb: CPack in the build folder's configuration, written into WORK_DIR.
if command -v cpack >/dev/null && command -v dpkg-deb >/dev/null; then
  cpack --config "$build/CPackConfig.cmake" -B "$work/deb" >"$work/cpack.log"
  deb="$(ls "$work"/deb/*.deb)"
  dpkg-deb -c "$deb" >"$work/deb/contents.txt"
  grep -q "./usr/bin/isotrace" "$work/deb/contents.txt" || { echo "FAIL: no usr/bin/isotrace in $deb"; exit 1; }
  dpkg-deb -f "$deb" Depends | grep -q libtomlplusplus3
  dpkg-deb -x "$deb" "$work/deb/root"
  run_from_elsewhere "$work/deb/root/usr/bin/isotrace" deb
  echo "ok: $(basename "$deb")"
else
  echo "no cpack or dpkg-deb here: the .deb was not built"
fi
