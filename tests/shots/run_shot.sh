#!/usr/bin/env bash
# One golden screenshot test: renders the case twice (the two PNGs must be byte-identical:
# simulation and llvmpipe are deterministic), then compares with the golden.
#   run_shot.sh NAME [drape shot options...]
# Environment: DRAPE_BIN, IMAGE_TOOL, GOLDEN_DIR, OUT_DIR (actual and diff images go there).
set -u
name=$1; shift
mkdir -p "$OUT_DIR"
actual=$OUT_DIR/$name.actual.png
again=$OUT_DIR/$name.again.png
diff=$OUT_DIR/$name.diff.png
golden=$GOLDEN_DIR/$name.png
rm -f "$actual" "$again" "$diff"

"$DRAPE_BIN" shot "$@" --out "$actual" || { echo "FAIL $name: drape shot exited $?"; exit 1; }
"$DRAPE_BIN" shot "$@" --out "$again" -q || { echo "FAIL $name: second drape shot exited $?"; exit 1; }
if ! cmp -s "$actual" "$again"; then
  echo "FAIL $name: two runs gave different PNGs: $actual $again"
  exit 1
fi
rm -f "$again"
if [ ! -f "$golden" ]; then
  echo "FAIL $name: no golden $golden (scripts/regen_goldens.sh makes them, deliberately)"
  echo "actual: $actual"
  exit 1
fi
"$IMAGE_TOOL" compare "$golden" "$actual" "$diff"
rc=$?
if [ $rc -ne 0 ]; then
  echo "FAIL $name: differs from $golden"
  echo "actual: $actual"
  [ -f "$diff" ] && echo "diff:   $diff"
  exit 1
fi
echo "ok $name"
