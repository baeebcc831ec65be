#!/usr/bin/env bash
# `drape view` without a display: one clear stderr line naming the cause and pointing to the
# headless commands, exit code 2, no crash. Also: --screenshot without --frames is refused.
set -u
bin=${DRAPE_BIN:?DRAPE_BIN must name the drape executable}
fail() { echo "FAIL: $*"; exit 1; }

err=$(env -u DISPLAY -u WAYLAND_DISPLAY "$bin" view --frames 3 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "no display: exit $rc, want 2"
[ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || fail "no display: want one stderr line, got: $err"
printf '%s' "$err" | grep -q "drape run" || fail "no display: message does not point to drape run: $err"
printf '%s' "$err" | grep -q "drape shot" || fail "no display: message does not point to drape shot: $err"

err=$(env -u DISPLAY -u WAYLAND_DISPLAY "$bin" 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "plain drape without display: exit $rc, want 2"

err=$("$bin" view --screenshot /tmp/never.png 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 2 ] || fail "--screenshot without --frames: exit $rc, want 2"
printf '%s' "$err" | grep -q -- "--frames" || fail "--screenshot without --frames: unclear message: $err"
echo "ok"
