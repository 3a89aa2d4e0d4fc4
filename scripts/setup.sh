#!/usr/bin/env bash
# Installs, with apt-get, every package in scripts/packages.txt that is not installed yet.
# Idempotent: when everything is present it only checks and returns.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

# A name ending in "?" is optional: installed where the registry has it (Debian's `chromium`;
# Ubuntu 24.04 ships Chromium as a snap only), skipped with a message elsewhere. What needs it
# skips its tests there, saying why.
missing=()
while read -r pkg; do
  [[ -z "$pkg" || "$pkg" == \#* ]] && continue
  if [[ "$pkg" == *\? ]]; then
    pkg="${pkg%\?}"
    if ! apt-cache show "$pkg" >/dev/null 2>&1 ||
        apt-cache policy "$pkg" | grep -q "Candidate: (none)"; then
      dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" ||
        echo "setup: optional package $pkg is not in this system's registry; skipped"
      continue
    fi
  fi
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done <"$here/packages.txt"

if ((${#missing[@]} == 0)); then
  echo "setup: all packages present"
  exit 0
fi

sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
