#!/usr/bin/env bash
# Installs everything drape needs on a fresh Debian 12 machine. Safe to run again.
#   scripts/setup.sh          build packages + test packages
#   scripts/setup.sh --ray    the same and Ray in .venv (drape.sweep; scripts/test_long.sh)
# Creates .venv/ with glad2 (the GL loader generator) for the build, usd-core (Pixar's USD
# library) with which the tests read exported stages back, and what the Python module needs:
# nanobind and scikit-build-core to build it, NumPy and pytest for its tests, lizard (function
# lengths, tests/layering). Ray (240 MB
# installed) is asked for only by the sweep's test, a long one. The build puts the module in
# build/python, which a .pth file puts on .venv's path.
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

py_pkgs=('glad2==2.0.8' 'usd-core==26.11' 'nanobind==3.1.0' 'scikit-build-core==1.1.2' 'numpy==2.4.6'
         'pytest==9.2.0' 'lizard==1.26.2')
py_mods="glad pxr nanobind scikit_build_core numpy pytest lizard"
case ${1:-} in
  "") ;;
  --ray) py_pkgs+=('ray==2.60.0'); py_mods+=" ray" ;;
  *) echo "setup: unknown option '$1' (--ray)" >&2; exit 2 ;;
esac
if [ ! -x .venv/bin/python ] || ! .venv/bin/python -c "import importlib.util as u, sys
sys.exit(any(u.find_spec(m) is None for m in '$py_mods'.split()))" 2>/dev/null; then
  echo "setup: creating .venv with ${py_pkgs[*]}"
  [ -x .venv/bin/python ] || python3 -m venv .venv 2>/dev/null || { rm -rf .venv; python3 -m virtualenv .venv; }
  .venv/bin/python -m pip install -q --disable-pip-version-check "${py_pkgs[@]}"
fi
site=$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
echo "$PWD/${DRAPE_BUILD_DIR:-build}/python" >"$site/drape_build_tree.pth"
echo "setup: ok"
