#!/usr/bin/env bash
# The committed mesh assets are exactly what scripts/gen_meshes.py makes (deterministic, no
# hand edits). Usage: bash tests/cli/mesh_assets_test.sh PYTHON REPO_ROOT
set -u
py=${1:?python}
root=${2:?repo root}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$py" "$root/scripts/gen_meshes.py" --out "$tmp" >/dev/null || { echo "FAIL: generator exited $?"; exit 1; }
fail=0
count=0
while IFS= read -r -d '' made; do
  rel=${made#"$tmp"/}
  count=$((count + 1))
  cmp -s "$made" "$root/assets/meshes/$rel" || { echo "FAIL: assets/meshes/$rel differs from the generator's output"; fail=1; }
done < <(find "$tmp" -name '*.obj' -print0)
[ "$count" -ge 3 ] || { echo "FAIL: the generator made only $count meshes"; fail=1; }
[ "$fail" -eq 0 ] && echo "all $count generated meshes match the committed assets"
exit "$fail"
