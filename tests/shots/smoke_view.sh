#!/usr/bin/env bash
# Real-window smoke test: the GLFW viewer under Xvfb runs N frames, writes its screenshot,
# exits 0, and the image is not blank (luma variance) and shows the cloth (its front colour).
# Environment: DRAPE_BIN, IMAGE_TOOL, OUT_DIR, CLOTH_RGB ("r g b", 0..1).
# Exit 77 (skipped) when xvfb-run is missing.
set -u
command -v xvfb-run >/dev/null || { echo "skip: xvfb-run not installed"; exit 77; }
mkdir -p "$OUT_DIR"
shot=$OUT_DIR/smoke_view.png
rm -f "$shot"
for mode in jacobi coloring hybrid; do
  xvfb-run -a -s '-screen 0 1280x720x24' \
    "$DRAPE_BIN" view --grid 40 --backend serial --mode "$mode" --frames 200 --screenshot "$shot"
  rc=$?
  [ $rc -eq 0 ] || { echo "FAIL: drape view ($mode) exited $rc"; exit 1; }
  [ -s "$shot" ] || { echo "FAIL: drape view ($mode) wrote no screenshot"; exit 1; }
  # Thresholds: a flat clear colour has variance 0; the draped scene with panels has
  # hundreds. 2000 cloth-coloured pixels is a small part of a 40x40 cloth at 1280x720.
  # shellcheck disable=SC2086
  "$IMAGE_TOOL" stats "$shot" $CLOTH_RGB 100 2000 || { echo "FAIL: $mode screenshot looks blank: $shot"; exit 1; }
done
echo "ok smoke_view"
