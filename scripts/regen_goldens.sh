#!/usr/bin/env bash
# Regenerates the golden screenshots: the ONE deliberate way to change them (the tests only
# ever compare). Run it after a change that is meant to alter the pictures, look at every
# image it wrote (git diff --stat tests/shots/golden tests/ui/golden; open the PNGs), and
# commit them with the change that explains them.
#   scripts/regen_goldens.sh [BUILD_DIR]      (default: build)
# Needs a build with the viewer (DRAPE_VIEWER=ON) and OSMesa; renders on llvmpipe, as the tests do.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
drape=$build/app/drape
ui_tests=$build/tests/drape_ui_tests
[ -x "$drape" ] || { echo "regen_goldens: $drape not built (ninja -C $build drape)" >&2; exit 2; }
[ -x "$ui_tests" ] || { echo "regen_goldens: $ui_tests not built (ninja -C $build drape_ui_tests)" >&2; exit 2; }
# Goldens must match committed code: a build of a tree with uncommitted renderer, solver or io
# changes makes goldens that the next clean build cannot reproduce.
if git -C "$root" rev-parse --git-dir >/dev/null 2>&1 &&
   [ -n "$(git -C "$root" status --porcelain -- app solver io third_party assets 2>/dev/null)" ]; then
  echo "regen_goldens: warning: uncommitted changes under app/ solver/ io/ third_party/ assets/;" \
       "build from a clean checkout (or commit first) so the goldens match the code" >&2
fi
export GALLIUM_DRIVER=llvmpipe MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=2 OMP_NUM_THREADS=2

golden=$root/tests/shots/golden
mkdir -p "$golden"
cd "$root"  # cases name files from the source root, as the tests run them
n=0
while read -r name args; do
  case $name in ''|'#'*) continue ;; esac
  # shellcheck disable=SC2086
  "$drape" shot $args --out "$golden/$name.png" -q
  n=$((n + 1))
done <"$root/tests/shots/cases.txt"
echo "regen_goldens: wrote $n scene goldens to $golden"

# The UI tests write their goldens instead of comparing only when told to, here.
DRAPE_UI_WRITE_GOLDENS=1 "$ui_tests" --gtest_brief=1
echo "regen_goldens: wrote the UI goldens to $root/tests/ui/golden"
echo "regen_goldens: now look at the images and commit them deliberately"
