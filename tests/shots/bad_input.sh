#!/usr/bin/env bash
# `drape shot` with bad input: one clear line on stderr, exit 2, nothing written or clobbered.
# Environment: DRAPE_BIN, OUT_DIR.
set -u
dir=$OUT_DIR/bad_input
rm -rf "$dir"; mkdir -p "$dir"
fails=0
base=(--grid 4 --backend serial --mode hybrid --frames 1)

expect_2() {  # expect_2 DESCRIPTION PATTERN ARGS... : exit 2, one stderr line matching PATTERN
  local what=$1 pattern=$2; shift 2
  "$DRAPE_BIN" shot "$@" >"$dir/out.txt" 2>"$dir/err.txt"
  local rc=$? lines
  lines=$(wc -l <"$dir/err.txt")
  if [ $rc -ne 2 ] || [ "$lines" -ne 1 ] || ! grep -qi -- "$pattern" "$dir/err.txt"; then
    echo "FAIL $what: rc=$rc (want 2), $lines stderr lines (want 1), want /$pattern/:"
    cat "$dir/err.txt"; fails=$((fails + 1))
  else
    echo "ok $what: $(cat "$dir/err.txt")"
  fi
}
no_leftovers() {  # nothing but the probe files may be in the directory
  local extra
  extra=$(ls -A "$dir" | grep -v -e '^out.txt$' -e '^err.txt$' -e '^keep.png$' -e '^sub$')
  if [ -n "$extra" ]; then echo "FAIL $1: left behind: $extra"; fails=$((fails + 1)); fi
}

expect_2 "missing directory" "cannot write" "${base[@]}" --out "$dir/missing/x.png"
mkdir -p "$dir/sub"
expect_2 "output is a directory" "not a regular file" "${base[@]}" --out "$dir/sub"
expect_2 "size 0" "--size" "${base[@]}" --size 0x0 --out "$dir/a.png"
expect_2 "width 0" "--size" "${base[@]}" --size 0x240 --out "$dir/a.png"
expect_2 "size 100000" "--size" "${base[@]}" --size 100000x100000 --out "$dir/a.png"
expect_2 "size junk" "--size" "${base[@]}" --size 320by240 --out "$dir/a.png"
expect_2 "negative size" "--size" "${base[@]}" --size -320x240 --out "$dir/a.png"
no_leftovers "bad sizes"
expect_2 "unknown view" "--view: foo not in" "${base[@]}" --view foo --out "$dir/a.png"
expect_2 "strain range 0" "--strain-range" "${base[@]}" --view strain --strain-range 0 --out "$dir/a.png"
expect_2 "strain range above 100 %" "--strain-range" "${base[@]}" --view strain --strain-range 150 --out "$dir/a.png"
no_leftovers "bad views"

# Outputs: a name's format, sequences and videos.
expect_2 "bmp name" "name it .png or .jpg" "${base[@]}" --out "$dir/a.bmp"
expect_2 "no extension" "name it .png or .jpg" "${base[@]}" --out "$dir/a"
expect_2 "no output" "give --out" "${base[@]}"
expect_2 "every without a sequence" "--every applies" "${base[@]}" --every 2 --out "$dir/a.png"
expect_2 "every zero" "--every must be >= 1" "${base[@]}" --every 0 --out "$dir/seq/"
expect_2 "nothing to record" "nothing to record" --grid 4 --frames 3 --every 5 --out "$dir/seq/"
echo x >"$dir/sub/file"
expect_2 "sequence folder is a file" "not a folder" "${base[@]}" --out "$dir/sub/file/"
expect_2 "video extension" "name it .mp4" "${base[@]}" --video "$dir/a.avi"
# drape with a PATH that holds no ffmpeg (the test's own tools keep theirs).
printf '#!/bin/sh\nPATH=/nonexistent exec "%s" "$@"\n' "$DRAPE_BIN" >"$OUT_DIR/drape_without_ffmpeg"
chmod +x "$OUT_DIR/drape_without_ffmpeg"
DRAPE_BIN=$OUT_DIR/drape_without_ffmpeg expect_2 "video without ffmpeg" "needs ffmpeg" "${base[@]}" --video "$dir/a.mp4"
rm "$dir/sub/file"
no_leftovers "outputs"

# No usable off-screen context: Mesa capped below GL 3.3 refuses the core 3.3 context.
echo "previous contents" >"$dir/keep.png"
MESA_GL_VERSION_OVERRIDE=3.0 expect_2 "no GL 3.3 context" "context" "${base[@]}" --out "$dir/keep.png"
if [ "$(cat "$dir/keep.png")" != "previous contents" ]; then
  echo "FAIL no GL 3.3 context: the existing output file was changed"; fails=$((fails + 1))
fi
no_leftovers "no context"

# A good run replaces the file whole.
if "$DRAPE_BIN" shot "${base[@]}" --size 64x48 --out "$dir/keep.png" -q 2>"$dir/err.txt" &&
   [ "$(head -c 8 "$dir/keep.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then
  echo "ok good run writes a PNG over the old file"
else
  echo "FAIL good run: $(cat "$dir/err.txt")"; fails=$((fails + 1))
fi
no_leftovers "good run"
[ $fails -eq 0 ]
