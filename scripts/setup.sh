#!/usr/bin/env bash
# Installs everything drape needs on a fresh Debian 12 machine. Safe to run again.
#   scripts/setup.sh          build packages + test packages
# Creates .venv/ with glad2 (the GL loader generator) for the build and usd-core (Pixar's USD
# library) with which the tests read exported stages back.
set -euo pipefail
cd "$(dirname "$0")/.."

pkgs=(build-essential cmake ninja-build pkg-config python3 python3-venv
      libcli11-dev nlohmann-json3-dev libtinyobjloader-dev libgtest-dev libhwy-dev
      libglfw3-dev libosmesa6-dev libgl1-mesa-dri libimgui-dev libstb-dev
      xvfb xauth imagemagick ffmpeg)
# Sanitizer and fuzzing builds (scripts/sanitize.sh): clang, its sanitizer and libFuzzer
# runtimes, LLVM's OpenMP (with Archer, for ThreadSanitizer) and llvm-symbolizer.
pkgs+=(clang libclang-rt-14-dev libomp-14-dev llvm-14)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c 'import glad, pxr.Usd' 2>/dev/null; then
  echo "setup: creating .venv with glad2 and usd-core"
  [ -x .venv/bin/python ] || python3 -m venv .venv 2>/dev/null || { rm -rf .venv; python3 -m virtualenv .venv; }
  .venv/bin/python -m pip install -q --disable-pip-version-check 'glad2==2.0.8' 'usd-core==26.11'
fi
echo "setup: ok"
