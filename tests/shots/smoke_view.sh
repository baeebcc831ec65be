#!/usr/bin/env bash
# Real-window smoke test: the GLFW viewer under Xvfb runs N frames, writes its screenshot,
# exits 0, and the image is not blank (luma variance) and shows the cloth (its front colour);
# then again with --no-ui, which must drop the panels.
# Environment: DRAPE_BIN, IMAGE_TOOL, OUT_DIR, CLOTH_RGB ("r g b", 0..1).
# Exit 77 (skipped) when xvfb-run is missing.
set -u
command -v xvfb-run >/dev/null || { echo "skip: xvfb-run not installed"; exit 77; }
mkdir -p "$OUT_DIR"
shot=$OUT_DIR/smoke_view.png
rm -f "$shot"
# The viewer's own default scene for CPUs (the seed's 5 m cloth, 100x100 cells) on omp.
xvfb-run -a -s '-screen 0 1280x720x24' \
  "$DRAPE_BIN" view --backend omp --mode hybrid --frames 120 --screenshot "$shot"
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: drape view exited $rc"; exit 1; }
[ -s "$shot" ] || { echo "FAIL: drape view wrote no screenshot"; exit 1; }
# Thresholds: a flat clear colour has variance 0, the draped scene with panels hundreds; the
# default cloth covers a large part of the window, 20000 pixels is a fraction of it.
# shellcheck disable=SC2086
"$IMAGE_TOOL" stats "$shot" $CLOTH_RGB 100 20000 || { echo "FAIL: the screenshot looks blank or shows no cloth: $shot"; exit 1; }
# --no-ui: the same frame without the panels (lockstep: the same simulated state), so the two
# screenshots differ, and the one without panels still shows the cloth.
bare=$OUT_DIR/smoke_view_no_ui.png
rm -f "$bare"
xvfb-run -a -s '-screen 0 1280x720x24' \
  "$DRAPE_BIN" view --backend omp --mode hybrid --frames 120 --no-ui --screenshot "$bare"
rc=$?
[ $rc -eq 0 ] || { echo "FAIL: drape view --no-ui exited $rc"; exit 1; }
# shellcheck disable=SC2086
"$IMAGE_TOOL" stats "$bare" $CLOTH_RGB 100 20000 || { echo "FAIL: --no-ui shows no cloth: $bare"; exit 1; }
if "$IMAGE_TOOL" compare "$shot" "$bare" "$OUT_DIR/smoke_view_no_ui.diff.png" >/dev/null; then
  echo "FAIL: --no-ui gave the same picture as with the panels"; exit 1
fi
echo "ok smoke_view"
