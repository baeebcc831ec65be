#!/usr/bin/env bash
# The committed collider meshes are exactly what scripts/gen_colliders.py makes.
# Usage: bash tests/cli/collider_assets_test.sh PYTHON REPO_ROOT
set -u
py=${1:?python}
root=${2:?repo root}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$py" "$root/scripts/gen_colliders.py" --out "$tmp" >/dev/null || { echo "FAIL: generator exited $?"; exit 1; }
fail=0
count=0
for made in "$tmp"/*.obj; do
  name=$(basename "$made")
  count=$((count + 1))
  cmp -s "$made" "$root/assets/colliders/$name" || { echo "FAIL: assets/colliders/$name differs from the generator's output"; fail=1; }
done
for committed in "$root"/assets/colliders/*.obj; do
  [ -e "$tmp/$(basename "$committed")" ] || { echo "FAIL: assets/colliders/$(basename "$committed") is not made by the generator"; fail=1; }
done
[ "$count" -ge 2 ] || { echo "FAIL: the generator made only $count meshes"; fail=1; }
[ "$fail" -eq 0 ] && echo "all $count generated collider meshes match the committed assets"
exit "$fail"
