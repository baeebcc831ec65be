#!/usr/bin/env bash
# The viewer-free CLI and the mesh assets: every asset runs (exit 0, one JSON object on
# stdout); bad meshes are refused with exit 2 and one line on stderr.
# Usage: DRAPE_BIN=path/to/drape bash tests/cli/mesh_cli_test.sh ASSET_DIR
set -u
bin=${DRAPE_BIN:?set DRAPE_BIN}
assets=${1:?asset dir}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }

count=0
for mesh in "$assets"/*.obj; do
  count=$((count + 1))
  for mode in hybrid coloring; do
    "$bin" run --mesh "$mesh" --frames 5 --backend omp --mode "$mode" --json >"$tmp/out" 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 0 ] || note "$mesh ($mode): exit $rc: $(head -c 300 "$tmp/err")"
    head -c 1 "$tmp/out" | grep -q '{' || note "$mesh ($mode): stdout is not a JSON object"
    grep -q '"frames"' "$tmp/out" || note "$mesh ($mode): no frames field in the JSON"
  done
done
[ "$count" -ge 3 ] || note "only $count assets in $assets"

expect_exit2() {  # name, then the mesh file
  "$bin" run --mesh "$2" --frames 1 --backend omp --json >"$tmp/out" 2>"$tmp/err"
  rc=$?
  [ "$rc" -eq 2 ] || note "$1: exit $rc, expected 2"
  lines=$(grep -c . "$tmp/err")
  [ "$lines" -ge 1 ] || note "$1: nothing on stderr"
  grep -q -i 'error' "$tmp/err" || grep -q "$(basename "$2")" "$tmp/err" || note "$1: stderr names neither error nor file"
}
expect_exit2 missing "$tmp/missing.obj"
: >"$tmp/empty.obj"; expect_exit2 empty "$tmp/empty.obj"
printf 'v 0 0 0\nv nan 0 0\nv 0 0 1\nf 1 2 3\n' >"$tmp/nan.obj"; expect_exit2 nan "$tmp/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 9\n' >"$tmp/range.obj"; expect_exit2 range "$tmp/range.obj"
printf 'v 0 0 0\nv 1 0 0\n' >"$tmp/notri.obj"; expect_exit2 notri "$tmp/notri.obj"

# A repairable mesh: accepted (exit 0) with a warning on stderr.
printf 'v 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 3 2\nf 1 4 3\nf 1 3 2\n' >"$tmp/dup.obj"
"$bin" run --mesh "$tmp/dup.obj" --frames 2 --backend omp --json >"$tmp/out" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 0 ] || note "dup: exit $rc"
grep -q 'duplicate' "$tmp/err" || note "dup: no warning on stderr"

[ "$fail" -eq 0 ] && echo "mesh CLI tests passed ($count assets)"
exit "$fail"
