#!/usr/bin/env bash
# CLI tests: good runs produce the documented JSON; every bad input gets one clear line on
# stderr and exit code 2. Needs DRAPE_BIN (set by CTest) and python3 (JSON checks).
set -u
bin=${DRAPE_BIN:?DRAPE_BIN must point at the drape executable}
pass=0; fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect_refused <description> <args...>: exit 2, exactly one line on stderr, nothing on stdout.
expect_refused() {
  local what=$1; shift
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  local rc=$?
  local lines; lines=$(grep -c . "$tmp/err")
  if [ $rc -ne 2 ]; then bad "$what: exit $rc, want 2 ($*)"; cat "$tmp/err"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$what: $lines stderr lines, want 1 ($*)"; cat "$tmp/err"; return; fi
  if [ -s "$tmp/out" ]; then bad "$what: printed to stdout ($*)"; return; fi
  ok
}

# JSON run with the documented keys.
"$bin" run --grid 12 --frames 5 --backend omp --mode hybrid --json >"$tmp/run.json" 2>"$tmp/err"
rc=$?
if [ $rc -eq 0 ] && python3 - "$tmp/run.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
keys = ["backend", "device", "threads", "mode", "particles", "constraints", "colors", "max_valence",
        "passes", "substeps", "frames", "ms_per_frame", "stretch_error_mean", "stretch_error_max",
        "min_y", "mean_y", "finite", "state_hash"]
missing = [k for k in keys if k not in r]
assert not missing, missing
assert r["backend"] == "omp" and r["mode"] == "hybrid", r
assert r["particles"] == 13 * 13 and r["frames"] == 5 and r["finite"] is True
assert r["colors"] >= r["max_valence"] == 12
assert all("size" in p and "independent" in p for p in r["passes"])
assert sum(p["size"] for p in r["passes"]) == r["constraints"]
assert len(r["state_hash"]) == 16 and int(r["state_hash"], 16) >= 0
PY
then ok; else bad "run --json keys (rc $rc)"; cat "$tmp/err"; fi

# --frames 0 reports the initial state; same inputs give the same hash.
"$bin" run --grid 8 --frames 0 --json --backend serial >"$tmp/a.json" 2>/dev/null || bad "frames 0"
"$bin" run --grid 8 --frames 0 --json --backend omp >"$tmp/b.json" 2>/dev/null || bad "frames 0 omp"
python3 -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); assert a["frames"]==0 and a["state_hash"]==b["state_hash"]' \
  "$tmp/a.json" "$tmp/b.json" && ok || bad "frames 0 hash"
for m in jacobi coloring hybrid seed; do
  h1=$("$bin" run --grid 10 --frames 8 --mode $m --threads 1 --backend omp --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["state_hash"])')
  h2=$("$bin" run --grid 10 --frames 8 --mode $m --threads 2 --backend omp --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["state_hash"])')
  [ -n "$h1" ] && [ "$h1" = "$h2" ] && ok || bad "hash across threads, mode $m: $h1 vs $h2"
done

# Plain-text report and help on every command.
"$bin" run --grid 6 --frames 2 --backend serial 2>/dev/null | grep -q "stretch error" && ok || bad "text report"
for c in "" run bench view shot; do
  "$bin" $c --help >"$tmp/help" 2>&1 && grep -qi "usage" "$tmp/help" && ok || bad "--help for '$c'"
done

# bench prints one JSON line per run.
"$bin" bench --backends serial,omp --modes jacobi,seed --grids 6,8 --frames 2 --warmup 0 >"$tmp/bench" 2>/dev/null
n=$(python3 -c 'import json,sys; print(sum(1 for l in open(sys.argv[1]) if json.loads(l)["finite"]))' "$tmp/bench")
[ "$n" = 8 ] && ok || bad "bench lines: $n, want 8"

# Bad input: one clear line, exit 2.
expect_refused "unknown option" run --bogus
expect_refused "unknown mode" run --mode gauss
expect_refused "unknown backend" run --backend metal
expect_refused "non-number frames" run --frames ten
expect_refused "negative frames" run --frames -1
expect_refused "zero substeps" run --substeps 0
expect_refused "negative substeps" run --substeps -5
expect_refused "grid zero" run --grid 0
expect_refused "grid negative" run --grid -4
expect_refused "grid junk" run --grid 12y7
expect_refused "grid zero side" run --grid 10x0
expect_refused "grid above limit" run --grid 100000
expect_refused "grid above limit 2" run --grid 5000x5000
expect_refused "dt nan" run --dt nan
expect_refused "dt inf" run --dt inf
expect_refused "dt negative" run --dt -0.01
expect_refused "dt zero" run --dt 0
expect_refused "threads negative" run --threads -2
expect_refused "jacobi scale nan" run --jacobi-scale nan
expect_refused "hybrid fraction" run --hybrid-fraction 2
expect_refused "pins" run --pins all
expect_refused "spacing negative" run --spacing -1
expect_refused "spacing nan" run --spacing nan
expect_refused "mesh missing" run --mesh "$tmp/none.obj"
expect_refused "bench bad backend" bench --backends omp,metal
expect_refused "bench bad mode" bench --modes jacobi,foo
expect_refused "bench bad grid" bench --grids 10,abc --frames 1
expect_refused "unknown command" fly
if [ -z "$(command -v nvidia-smi)" ] || ! nvidia-smi -L >/dev/null 2>&1; then
  expect_refused "cuda asked explicitly without a GPU" run --backend cuda --grid 4 --frames 1
fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
