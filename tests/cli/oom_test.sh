#!/usr/bin/env bash
# A cloth larger than the memory the process may use gets one line naming its size and exit 3
# (README), never a crash (signal) or a half-written report. The limit is set with
# `ulimit -v`; exit 77 (skip) where the shell cannot set it.
# Usage: DRAPE_BIN=path/to/drape bash tests/cli/oom_test.sh
set -u
bin=${DRAPE_BIN:?set DRAPE_BIN}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
note() { echo "FAIL: $*"; fail=1; }
( ulimit -v 600000 ) 2>/dev/null || { echo "ulimit -v not available: skipped"; exit 77; }

# (grid, what fails): 2000 fails building the model, 1000 fits the model (~140 MB) but not
# the simulation (~0.85 GB); both under a 600 MB address-space limit.
for grid in 2000 1000; do
  for backend in serial omp; do
    ( ulimit -v 600000; exec "$bin" run --grid "$grid" --frames 1 --backend "$backend" --json ) >"$tmp/out" 2>"$tmp/err"
    rc=$?
    what="--grid $grid --backend $backend"
    [ "$rc" -eq 3 ] || note "$what: exit $rc under the memory limit, want 3: $(head -c 300 "$tmp/err")"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || note "$what: expected one line on stderr, got: $(head -c 500 "$tmp/err")"
    grep -q "out of memory" "$tmp/err" || note "$what: no 'out of memory': $(head -c 300 "$tmp/err")"
    grep -q "$(( (grid + 1) * (grid + 1) )) particles" "$tmp/err" || note "$what: the size is not named: $(head -c 300 "$tmp/err")"
    [ ! -s "$tmp/out" ] || note "$what: wrote to stdout: $(head -c 200 "$tmp/out")"
  done
done
# Without the limit the same command line is fine (the limit, not the input, was the problem).
"$bin" run --grid 100 --frames 1 --backend serial --json >"$tmp/out" 2>"$tmp/err" || note "grid 100 without a limit: exit $?"
[ "$fail" -eq 0 ] && echo "out-of-memory cases: one line naming the size, no crash"
exit "$fail"
