#!/usr/bin/env bash
# The committed stress meshes are exactly what scripts/gen_hostile_meshes.py makes
# (deterministic, no hand edits). Usage: bash tests/cli/stress_meshes_test.sh PYTHON REPO_ROOT
set -u
py=${1:?python}
root=${2:?repo root}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$py" "$root/scripts/gen_hostile_meshes.py" --out "$tmp" >/dev/null || { echo "FAIL: generator exited $?"; exit 1; }
fail=0
count=0
for made in "$tmp"/*.obj; do
  count=$((count + 1))
  name=$(basename "$made")
  cmp -s "$made" "$root/assets/meshes/stress/$name" || { echo "FAIL: assets/meshes/stress/$name differs from the generator's output"; fail=1; }
done
[ "$count" -ge 6 ] || { echo "FAIL: the generator made only $count meshes"; fail=1; }
[ "$fail" -eq 0 ] && echo "all $count generated stress meshes match the committed assets"
exit "$fail"
