#!/usr/bin/env bash
# Out of memory under an address-space limit (ulimit -v): one clear line naming the size and
# exit 3 (README), never a crash; and the up-front check of a frame refuses only what does not
# fit. Not for sanitizer builds: ASan and TSan reserve terabytes of address space at start.
# Needs DRAPE_BIN; shot and view cases run where the viewer is built.
set -u
bin=${DRAPE_BIN:?DRAPE_BIN must point at the drape executable}
export MESA_SHADER_CACHE_DISABLE=true LP_NUM_THREADS=2 GALLIUM_DRIVER=llvmpipe OMP_WAIT_POLICY=passive
pass=0; fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect_oom <description> <limit KiB> <needle> <args...>: exit 3, one stderr line with
# "out of memory" and <needle>, nothing on stdout.
expect_oom() {
  local what=$1 limit=$2 needle=$3; shift 3
  (ulimit -v "$limit"; exec "$bin" "$@") >"$tmp/out" 2>"$tmp/err" </dev/null
  local rc=$? lines
  lines=$(grep -c . "$tmp/err")
  if [ $rc -ne 3 ]; then bad "$what: exit $rc, want 3 ($*)"; cat "$tmp/err"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$what: $lines stderr lines, want 1"; cat "$tmp/err"; return; fi
  if [ -s "$tmp/out" ]; then bad "$what: printed to stdout"; return; fi
  if ! grep -qF "out of memory" "$tmp/err" || ! grep -qF -- "$needle" "$tmp/err"; then
    bad "$what: stderr lacks 'out of memory' or '$needle'"; cat "$tmp/err"; return
  fi
  echo "ok $what: $(cat "$tmp/err")"; ok
}

# A 2000x2000 grid: 4 million particles, 24 million constraints. Under 600 MB building the
# grid fails; under 1.6 GB the grid fits and setting up the solver does not.
expect_oom "grid build" 600000 "4004001 particles" run --grid 2000 --frames 1 --backend serial
expect_oom "solver setup" 1600000 "4004001 particles" run --grid 2000 --frames 1 --backend serial

if "$bin" shot --help 2>/dev/null | grep -q -- --size; then
  # 8192x8192 needs about 1.8 GB: refused under 1 GB before anything is built (OSMesa used to
  # segfault inside the shader compiler here), and nothing is written.
  expect_oom "shot 8192x8192" 1000000 "--size 8192x8192" \
    shot --grid 4 --frames 1 --backend serial --size 8192x8192 --out "$tmp/big.png"
  [ ! -e "$tmp/big.png" ] && ok || bad "shot 8192x8192 wrote a file"
  # The same limit leaves room for a small shot: the check refuses only what does not fit.
  if (ulimit -v 1000000; exec "$bin" shot --grid 4 --frames 1 --backend serial --size 64x48 \
        --out "$tmp/small.png" -q) 2>"$tmp/err" && [ -s "$tmp/small.png" ]; then ok
  else bad "small shot under 1 GB: $(cat "$tmp/err")"; fi
  # The viewer checks its window before it needs a display.
  expect_oom "view 8192x8192" 1000000 "8192x8192 window" \
    view --grid 4 --frames 1 --width 8192 --height 8192 --screenshot "$tmp/view.png"
fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
