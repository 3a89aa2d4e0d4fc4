#!/usr/bin/env bash
# report.html of compare, bench and pareto opened in headless Chromium (browser_check.py):
# every image and figure loaded, figure text inside its canvas, no console error; a screenshot
# of each page is left in OUT. Exit 77 (CTest: skipped, with the reason printed) where this
# machine has no Chromium.
#   browser_test.sh ISOTRACE OUT
set -euo pipefail
isotrace="$1"
out="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if ! command -v chromium >/dev/null && ! command -v chromium-browser >/dev/null; then
  echo "SKIP: no Chromium here (Debian: apt-get install chromium, listed in scripts/packages.txt);"
  echo "      report.html was not opened in a browser"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"

# Every path this machine runs (cpu, and glsl and glsl-compute on llvmpipe without a GPU), at a
# size that takes seconds, with the reference's accuracy.
"$isotrace" compare scenes/default.toml --paths all --size 160x90 --frames 3 --warmup 1 \
  -o "$out/compare" >/dev/null
"$isotrace" bench scenes/default.toml --paths cpu --sizes 64x36 --frames 2 --warmup 0 \
  -o "$out/bench" >/dev/null 2>&1
"$isotrace" pareto scenes/default.toml --paths cpu --tests taylor --refiners ridders \
  --steps 0.2,0.4 --size 64x36 --frames 2 --warmup 0 -o "$out/pareto" >/dev/null 2>&1

# compare: each path's picture and three heatmaps per pair, the two frame-time figures.
paths=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["paths"]))' \
  "$out/compare/report.json")
images=$((paths + 3 * paths * (paths - 1) / 2))
python3 "$here/browser_check.py" "$out/compare/report.html" --screenshot "$out/compare.png" \
  --min-images "$images" --min-figures 2 --min-tables 5
python3 "$here/browser_check.py" "$out/bench.html" --screenshot "$out/bench.png" --min-tables 1
python3 "$here/browser_check.py" "$out/pareto/report.html" --screenshot "$out/pareto.png" \
  --min-figures 1 --min-tables 2
