#!/usr/bin/env bash
# CLI tests: good runs produce the documented JSON; every bad input gets one clear line on
# stderr and exit code 2. Needs DRAPE_BIN and LIST_MODES (the drape_list_modes program; both set
# by CTest) and python3 (JSON checks).
set -u
bin=${DRAPE_BIN:?DRAPE_BIN must point at the drape executable}
modes=$("${LIST_MODES:?LIST_MODES must point at drape_list_modes}") || { echo "FAIL: $LIST_MODES"; exit 1; }
pass=0; fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

ok()  { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect_refused <description> <needle> <args...>: exit 2, exactly one line on stderr that
# contains <needle> (the reason, not just any complaint), nothing on stdout.
expect_refused() {
  local what=$1 needle=$2; shift 2
  "$bin" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  local rc=$?
  local lines; lines=$(grep -c . "$tmp/err")
  if [ $rc -ne 2 ]; then bad "$what: exit $rc, want 2 ($*)"; cat "$tmp/err"; return; fi
  if [ "$lines" -ne 1 ]; then bad "$what: $lines stderr lines, want 1 ($*)"; cat "$tmp/err"; return; fi
  if [ -s "$tmp/out" ]; then bad "$what: printed to stdout ($*)"; return; fi
  if ! grep -qiF -- "$needle" "$tmp/err"; then bad "$what: stderr lacks '$needle' ($*)"; cat "$tmp/err"; return; fi
  if tr -d '\n' <"$tmp/err" | LC_ALL=C grep -q '[[:cntrl:]]'; then bad "$what: control bytes on stderr ($*)"; return; fi
  ok
}
assets=$(cd "$(dirname "$0")/../../assets" && pwd)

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
# After contact (frame 30), on a mesh whose hybrid plan has a Jacobi tail: same hash for
# serial and omp at 1 and 2 threads, and different hashes for different modes.
hashes=""
for m in $modes; do
  hs=""
  for b in "serial --threads 1" "omp --threads 1" "omp --threads 2"; do
    hs="$hs $("$bin" run --mesh "$assets/meshes/square_jitter.obj" --frames 30 --mode $m --backend $b --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["state_hash"])')"
  done
  set -- $hs
  [ $# -eq 3 ] && [ "$1" = "$2" ] && [ "$2" = "$3" ] && ok || bad "hash across backends/threads, mode $m:$hs"
  hashes="$hashes $1"
done
[ "$(echo $hashes | tr ' ' '\n' | sort -u | wc -l)" = "$(echo $modes | wc -w)" ] && ok || bad "modes should differ after contact:$hashes"
"$bin" run --grid 6 --spacing 0.02 --frames 1 --json 2>/dev/null | grep -q '"particles":49' && ok || bad "--spacing accepted"
"$bin" bench --backends serial --modes jacobi --grids 4 --frames 3 --warmup 2 2>/dev/null | grep -q '"frames":3' && ok || bad "bench frames = timed frames"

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
expect_refused "unknown option" "bogus" run --bogus
expect_refused "unknown mode" "gauss" run --mode gauss
expect_refused "unknown backend" "metal" run --backend metal
expect_refused "non-number frames" "frames" run --frames ten
expect_refused "negative frames" "--frames" run --frames -1
expect_refused "zero substeps" "substeps" run --substeps 0
expect_refused "negative substeps" "substeps" run --substeps -5
expect_refused "grid zero" "--grid" run --grid 0
expect_refused "grid negative" "--grid" run --grid -4
expect_refused "grid junk" "--grid" run --grid 12y7
expect_refused "grid zero side" "--grid" run --grid 10x0
expect_refused "grid above limit" "limit" run --grid 100000
expect_refused "grid above limit 2" "limit" run --grid 5000x5000
expect_refused "dt nan" "--dt" run --dt nan
expect_refused "dt inf" "--dt" run --dt inf
expect_refused "dt negative" "--dt" run --dt -0.01
expect_refused "dt zero" "--dt" run --dt 0
expect_refused "threads negative" "--threads" run --threads -2
expect_refused "cuda variant" "--cuda-variant" run --grid 4 --frames 1 --cuda-variant warp-speed
expect_refused "cuda variant (bench)" "--cuda-variant" bench --grids 4 --frames 1 --cuda-variant ""
"$bin" run --grid 4 --frames 1 --backend serial --cuda-variant launch --quiet >/dev/null 2>&1 && ok || bad "cuda variant on a CPU backend"
expect_refused "jacobi scale nan" "--jacobi-scale" run --jacobi-scale nan
expect_refused "hybrid fraction" "--hybrid-fraction" run --hybrid-fraction 2
expect_refused "pins" "--pins" run --pins all
expect_refused "spacing negative" "--spacing: the grid spacing must" run --spacing -1
expect_refused "spacing nan" "--spacing: the grid spacing must" run --spacing nan
expect_refused "mesh missing" "none.obj" run --mesh "$tmp/none.obj"
expect_refused "bench bad backend" "metal" bench --backends omp,metal
expect_refused "bench bad mode" "foo" bench --modes jacobi,foo
expect_refused "bench bad grid" "abc" bench --grids 10,abc --frames 1
expect_refused "unknown command" "fly" fly
expect_refused "hybrid fraction -1" "--hybrid-fraction" run --hybrid-fraction -1
expect_refused "tile size below 4" "--tile-size" run --mode tiled --tile-size 3
expect_refused "tile size above 64" "--tile-size" run --tile-size 65
"$bin" run --grid 20 --mode tiled --tile-size 8 --frames 1 --backend serial --json 2>/dev/null |
  python3 -c 'import json,sys; r=json.load(sys.stdin); t=[p for p in r["passes"] if "tiles" in p]; assert r["tile_size"]==8 and len(t)==3 and t[0]["tiles"]==9, r' \
  && ok || bad "--tile-size 8: 3 tiled passes, 3 x 3 tiles"
expect_refused "empty grid" "empty" run --grid ""
expect_refused "empty mesh" "empty" run --mesh ""
expect_refused "frames above the cap" "--frames" run --frames 2000000
expect_refused "substeps below float resolution" "substep" run --grid 4 --substeps 300
expect_refused "tiny dt" "substep" run --grid 4 --dt 1e-30
expect_refused "bench takes no --grid" "grid" bench --grid 7
expect_refused "tethers neither on nor off" "--tethers" run --grid 4 --tethers maybe
# Tethers: on by default, tethering every free particle of a pinned cloth; off on request.
"$bin" run --grid 10 --pins corners --no-sphere --frames 20 --backend serial --json 2>/dev/null |
  python3 -c 'import json,sys; r=json.load(sys.stdin); assert r["tethers"] is True and r["tethered_particles"]==119 and r["pin_stretch_max"]<0.02, r' \
  && ok || bad "tethers on by default on a pinned grid"
"$bin" run --grid 10 --pins corners --no-sphere --frames 20 --backend serial --tethers off --json 2>/dev/null |
  python3 -c 'import json,sys; r=json.load(sys.stdin); assert r["tethers"] is False and r["tethered_particles"]==0, r' \
  && ok || bad "--tethers off"

# Scene files and exports: refused with one line and exit 2, and nothing left behind.
out=$tmp/outputs; mkdir -p "$out"
echo '{"sphere": {"radias": 1}}' >"$tmp/bad_key.json"
echo '{"sphere": {"radius": -1}}' >"$tmp/bad_value.json"
echo '{"sphere": {"radius": 1,' >"$tmp/bad_json.json"
echo '{"step": {"frame_dt": 0.005}}' >"$tmp/short_dt.json"
echo '{"cloth": {"grid": [6, 6], "spacing": 0.1}, "step": {"substeps": 12}, "solve": {"mode": "jacobi"}}' >"$tmp/small.json"
expect_refused "scene missing" "no such file" run --scene "$tmp/none.json"
expect_refused "scene is a folder" "not a regular file" run --scene "$tmp"
expect_refused "scene empty name" "empty" run --scene ""
expect_refused "scene unknown key" "unknown key 'sphere.radias'" run --scene "$tmp/bad_key.json"
expect_refused "scene bad value" "sphere.radius: the sphere radius" run --scene "$tmp/bad_value.json"
expect_refused "scene not JSON" "not JSON" run --scene "$tmp/bad_json.json"
echo '{"colliders": [{"type": "box", "motion": {"keys": [{"time": 1, "center": [0, 1, 0]}, {"time": 0, "center": [0, 2, 0]}]}}]}' >"$tmp/bad_motion.json"
expect_refused "scene motion keys out of order" "motion key 2: the times must ascend" run --scene "$tmp/bad_motion.json"
echo '{"colliders": [{"type": "capsule", "attach": {"within": "near"}}]}' >"$tmp/bad_attach.json"
expect_refused "scene attach not a number" "attach: within: must be a number" run --scene "$tmp/bad_attach.json"
expect_refused "option over the file, bad together" "--substeps: the substep" run --scene "$tmp/short_dt.json" --substeps 60
expect_refused "export obj onto a file" "not a folder" run --grid 4 --frames 2 --export-obj "$tmp/small.json"
expect_refused "export usd extension" ".usda" run --grid 4 --frames 2 --export-usd "$out/c.usd"
expect_refused "export usd below a file" "is not a folder" run --grid 4 --frames 2 --export-usd "$tmp/small.json/c.usda"
expect_refused "every zero" "--every must be >= 1" run --grid 4 --frames 2 --every 0 --export-obj "$out/seq"
expect_refused "every without export" "--every applies" run --grid 4 --frames 2 --every 2
expect_refused "nothing to export" "nothing to export" run --grid 4 --frames 1 --every 2 --export-usd "$out/c.usda"
expect_refused "bad scene with export" "unknown key" run --scene "$tmp/bad_key.json" --export-obj "$out/seq" --export-usd "$out/c.usda"
expect_refused "bench takes no --scene" "scene" bench --scene "$tmp/small.json"
[ -z "$(ls -A "$out")" ] && ok || bad "refused runs left files behind: $(ls -A "$out")"

# The build's copy of assets/ next to drape is complete: its example scenes find their meshes
# and colliders there (the copy once lacked colliders/: "table.obj: no such file").
build_assets="$(dirname "$bin")/assets"
for f in "$build_assets"/scenes/*.json; do
  "$bin" run --scene "$f" --frames 1 --grid 8 --backend serial -q >/dev/null 2>"$tmp/err" && ok ||
    { bad "scene $f of the build's assets"; cat "$tmp/err"; }
done
[ -f "$build_assets/colliders/table.obj" ] && ok || bad "the build's assets lack colliders/table.obj"

# --pin I,J,...: those particles pinned, reported as the scene file's cloth.pins list (which
# replays the run); bad indices refused naming --pin.
"$bin" run --grid 8 --pin 0,80 --frames 10 --backend serial --json >"$tmp/pin.json" 2>"$tmp/err" &&
  "$bin" run --grid 8 --frames 10 --backend serial --json >"$tmp/nopin.json" 2>/dev/null &&
  python3 - "$tmp/pin.json" "$tmp/nopin.json" "$tmp/pin_scene.json" <<'PY' && ok || { bad "--pin 0,80"; cat "$tmp/err"; }
import json, sys
r, free = (json.load(open(f)) for f in sys.argv[1:3])
assert r["scene_file"]["cloth"]["pins"] == [0, 80], r["scene_file"]["cloth"]
assert r["state_hash"] != free["state_hash"]
json.dump(r["scene_file"], open(sys.argv[3], "w"))
PY
"$bin" run --scene "$tmp/pin_scene.json" --frames 10 --json 2>/dev/null | python3 -c '
import json, sys; a = json.load(open(sys.argv[1])); b = json.load(sys.stdin); assert a["state_hash"] == b["state_hash"]' \
  "$tmp/pin.json" && ok || bad "a pin list replays"
expect_refused "pin beyond the grid" "--pin: pinned particle 81 is beyond the cloth's 81 particles" run --grid 8 --pin 3,81
expect_refused "pin not an index" "--pin wants particle indices" run --grid 8 --pin 1,x
expect_refused "pin negative" "--pin wants particle indices" run --grid 8 --pin -1
expect_refused "pin twice" "particle 3 is pinned twice" run --grid 8 --pin 3,3
expect_refused "pins and pin" "--pins and --pin exclude each other" run --grid 8 --pins corners --pin 3

# Wording: plurals follow the count; every message of a command starts "drape <command>: ",
# CLI11's parse errors too; the report's median solver step is told apart from the progress
# line's mean wall time, which the report gives too.
echo '{"sphere": {"on": false}, "ground": {"on": false}}' >"$tmp/bare.json"  # the box is the one collider
"$bin" run --scene "$tmp/bare.json" --grid 4 --frames 1 --threads 1 --backend omp --box 0,0.2,0,0.1,0.1,0.1 >"$tmp/one.txt" 2>/dev/null
grep -q "1 thread)" "$tmp/one.txt" && grep -q "1 frame x 30 substeps" "$tmp/one.txt" && grep -q "1 collider," "$tmp/one.txt" &&
  ! grep -qE "\b1 (threads|frames|colliders)\b" "$tmp/one.txt" && ok || { bad "plurals in the report"; cat "$tmp/one.txt"; }
grep -q "ms/frame (the median solver step), .* ms/frame wall (mean, as the progress line)" "$tmp/one.txt" && ok ||
  { bad "the report's two ms/frame figures are not told apart"; cat "$tmp/one.txt"; }
"$bin" run --grid 4 --frames 2 --json 2>/dev/null | python3 -c 'import json,sys; r=json.load(sys.stdin); assert r["wall_ms_per_frame"] > 0' &&
  ok || bad "run --json reports wall_ms_per_frame"
for cmd in run bench shot view; do
  "$bin" $cmd --frames x >/dev/null 2>"$tmp/err"
  grep -q "^drape $cmd: --frames" "$tmp/err" && ok ||
    { bad "$cmd: parse error without the 'drape $cmd: ' prefix"; cat "$tmp/err"; }
done
"$bin" run --no-such-option >/dev/null 2>"$tmp/err"; grep -q "^drape run: .*(see drape run --help)" "$tmp/err" && ok ||
  { bad "unknown option message"; cat "$tmp/err"; }

# A scene file sets the scene; options override it; run without --grid says which default it took.
"$bin" run --scene "$tmp/small.json" --frames 2 --backend serial --json >"$tmp/s.json" 2>/dev/null &&
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["particles"]==49 and r["mode"]=="jacobi" and r["substeps"]==12, r' "$tmp/s.json" \
  && ok || bad "scene file values"
"$bin" run --scene "$tmp/small.json" --frames 2 --backend serial --mode coloring --substeps 7 --json >"$tmp/s.json" 2>/dev/null &&
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["mode"]=="coloring" and r["substeps"]==7 and r["particles"]==49, r' "$tmp/s.json" \
  && ok || bad "options override the scene file"
"$bin" run --frames 1 --backend serial 2>"$tmp/err" >/dev/null && grep -q "default scene: " "$tmp/err" && ok || bad "run without --grid names its default scene: $(cat "$tmp/err")"

# --version everywhere; bench: a table on a terminal, JSON lines when piped.
for c in "" run bench view shot; do
  "$bin" $c --version 2>&1 | grep -q "^drape [0-9]" && ok || bad "--version for '$c'"
done
if command -v script >/dev/null; then
  script -qec "$bin bench --backends serial --modes jacobi --grids 4,6 --frames 1 --warmup 0" /dev/null >"$tmp/table" 2>&1
  grep -q "ms/frame" "$tmp/table" && [ "$(grep -c '^serial  jacobi' "$tmp/table")" = 2 ] && ! grep -q '{' "$tmp/table" \
    && ok || bad "bench table on a terminal: $(cat "$tmp/table")"
  script -qec "$bin bench --json --backends serial --modes jacobi --grids 4 --frames 1 --warmup 0" /dev/null >"$tmp/table" 2>&1
  grep -q '^{.*"backend":"serial"' "$tmp/table" && ok || bad "bench --json on a terminal"
fi

if [ -z "$(command -v nvidia-smi)" ] || ! nvidia-smi -L >/dev/null 2>&1; then
  expect_refused "cuda asked explicitly without a GPU" "cuda" run --backend cuda --grid 4 --frames 1
  if "$bin" --version | grep -q "CUDA backend: built"; then  # the runtime's "driver version is insufficient", in words
    expect_refused "cuda without a driver" "no NVIDIA GPU or driver found" run --backend cuda --grid 4 --frames 1
  fi
fi

# Contacts: the folded cloth piles up without interpenetrating with --self-collision and not
# without it; the table holds a cloth with no particle inside it; box and capsule colliders.
fold="--grid 16 --spacing 0.0625 --folds 2 --fold-gap 0.2 --compliance 0,0,1e-2 --no-sphere --frames 90 --backend serial --json"
"$bin" run $fold >"$tmp/off.json" 2>"$tmp/err" || bad "folded run (off)"
"$bin" run $fold --self-collision --collision-radius 0.03 >"$tmp/on.json" 2>"$tmp/err" || bad "folded run (on)"
python3 - "$tmp/off.json" "$tmp/on.json" <<'PY' && ok || bad "self-collision keeps the folded layers apart"
import json, sys
off, on = (json.load(open(f)) for f in sys.argv[1:])
assert off["self_collision"] is False and on["self_collision"] is True, (off, on)
assert abs(on["collision_radius"] - 0.03) < 1e-6, on["collision_radius"]
assert off["close_pairs"] > 0 and on["close_pairs"] == 0, (off["close_pairs"], on["close_pairs"])
assert on["last_frame_stage_ms"]["collision"] > 0 and off["last_frame_stage_ms"]["collision"] == 0
PY
"$bin" run --grid 20 --spacing 0.07 --collider "$assets/colliders/table.obj" --no-sphere --friction 0.3 --frames 90 \
  --backend omp --json >"$tmp/table.json" 2>"$tmp/err" || { bad "table run"; cat "$tmp/err"; }
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); assert r["colliders"]==2 and [c["name"] for c in r["collider_list"]]==["Mesh_1","Ground"] and r["inside_colliders"]==0 and r["min_y"]>0.3, r' \
  "$tmp/table.json" && ok || bad "cloth rests on the table, none inside"
"$bin" run --grid 12 --spacing 0.1 --box 0,0.3,0,0.3,0.3,0.3,0,45,0 --capsule -1,0.2,0,1,0.2,0,0.1 --no-sphere \
  --copies 2 --frames 60 --json 2>/dev/null | python3 -c 'import json,sys; r=json.load(sys.stdin); assert r["colliders"]==3 and r["inside_colliders"]==0 and r["particles"]==2*169, r' \
  && ok || bad "box, capsule and copies"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmp/open.obj"
printf 'v 0 0 nan\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n' >"$tmp/nan.obj"
expect_refused "collision radius zero" "--collision-radius" run --self-collision --collision-radius 0
expect_refused "collision radius negative" "--collision-radius" run --self-collision --collision-radius -0.01
expect_refused "collision radius nan" "--collision-radius" run --self-collision --collision-radius nan
expect_refused "collision radius above the cloth" "larger than the cloth" run --grid 4 --spacing 0.1 --self-collision --collision-radius 5
expect_refused "collider missing" "none.obj" run --grid 4 --collider "$tmp/none.obj"
# An open surface is accepted: what it is made of is reported on stderr, as information.
"$bin" run --grid 4 --collider "$tmp/open.obj" --frames 2 >/dev/null 2>"$tmp/err" \
  && grep -qF "open.obj: 1 piece (0 closed, 1 open: 1 thin sheets, two-sided" "$tmp/err" \
  && ok || { bad "an open collider is accepted and reported"; cat "$tmp/err"; }
expect_refused "collider nan" "nan.obj" run --grid 4 --collider "$tmp/nan.obj"
expect_refused "box numbers" "--box" run --grid 4 --box 0,1,0,1,1
expect_refused "box size" "half extents" run --grid 4 --box 0,1,0,1,-1,1
expect_refused "box junk" "--box" run --grid 4 --box 0,1,x,1,1,1
expect_refused "capsule nan" "--capsule" run --grid 4 --capsule 0,0,0,1,1,1,nan
expect_refused "capsule radius" "capsule radius" run --grid 4 --capsule 0,0,0,1,1,1,0
expect_refused "folds negative" "--folds" run --grid 4 --folds -1
expect_refused "folds that do not fit" "do not fit" run --grid 8 --folds 6
"$bin" run --mesh "$assets/meshes/disc.obj" --folds 1 --fold-gap 0.1 --frames 5 --self-collision --backend serial --json 2>/dev/null \
  | python3 -c 'import json,sys; r=json.load(sys.stdin); assert r["finite"] and r["close_pairs"]==0, r' && ok || bad "a flat mesh folds too"
expect_refused "fold gap" "--fold-gap" run --grid 4 --folds 1 --fold-gap 0
expect_refused "copies zero" "--copies" run --grid 4 --copies 0
expect_refused "copy offset" "--copy-offset" run --grid 4 --copies 2 --copy-offset 0,1
expect_refused "compliance negative" "--compliance" run --grid 4 --compliance 0,-1,0
expect_refused "friction" "--friction" run --grid 4 --friction 2
expect_refused "thickness" "--thickness" run --grid 4 --thickness nan

# Contacts in scene files: a file gives the run its options give (its mesh collider read beside
# it), the report's scene_file replays it, --box adds to the file's colliders; bad keys named.
mkdir -p "$tmp/c" && cp "$assets/colliders/table.obj" "$tmp/c/table.obj"
cat >"$tmp/contacts.json" <<'JSON'
{"cloth": {"grid": [12, 12], "spacing": 0.1, "copies": 2}, "sphere": {"on": false},
 "colliders": [{"type": "mesh", "file": "c/table.obj"}, {"type": "capsule", "a": [-1, 0.2, 0], "b": [1, 0.2, 0], "radius": 0.1}],
 "contact": {"self_collision": true, "collision_radius": 0.03, "friction": 0.3}}
JSON
"$bin" run --scene "$tmp/contacts.json" --frames 30 --backend serial -q --json >"$tmp/file.json" 2>"$tmp/err" || { bad "contacts scene file"; cat "$tmp/err"; }
"$bin" run --grid 12 --spacing 0.1 --copies 2 --no-sphere --collider "$tmp/c/table.obj" --capsule -1,0.2,0,1,0.2,0,0.1 \
  --self-collision --collision-radius 0.03 --friction 0.3 --frames 30 --backend serial -q --json >"$tmp/opts.json" 2>"$tmp/err" || bad "contacts options"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); json.dump(r["scene_file"], open(sys.argv[2], "w"))' "$tmp/file.json" "$tmp/replay.json"
"$bin" run --scene "$tmp/replay.json" --frames 30 -q --json >"$tmp/replayed.json" 2>"$tmp/err" || { bad "contacts replay"; cat "$tmp/err"; }
"$bin" run --scene "$tmp/contacts.json" --box 0,0.2,0,0.1,0.1,0.1 --frames 1 --backend serial -q --json >"$tmp/more.json" 2>/dev/null || bad "--box over the file"
python3 - "$tmp/file.json" "$tmp/opts.json" "$tmp/replayed.json" "$tmp/more.json" <<'PY' && ok || bad "contacts from a scene file"
import json, sys
f, o, r, m = (json.load(open(p)) for p in sys.argv[1:])
assert f["state_hash"] == o["state_hash"] == r["state_hash"], (f["state_hash"], o["state_hash"], r["state_hash"])
assert f["colliders"] == 3 and f["self_collision"] is True and abs(f["collision_radius"] - 0.03) < 1e-7, f
assert f["scene_file"]["contact"]["collision_radius"] == 0.03 and f["scene_file"]["cloth"]["copies"] == 2, f["scene_file"]
assert [c["type"] for c in m["scene_file"]["colliders"]] == ["mesh", "capsule", "box"], m["scene_file"]["colliders"]
PY
echo '{"colliders": [{"type": "box", "half_extents": [1, -1, 1]}]}' >"$tmp/bad_box.json"
echo '{"colliders": [{"type": "cone"}]}' >"$tmp/bad_type.json"
echo '{"colliders": [{"type": "mesh", "file": "none.obj"}]}' >"$tmp/no_mesh.json"
echo '{"contact": {"collision_radius": 0}}' >"$tmp/zero_radius.json"
echo '{"cloth": {"grid": [4, 4], "spacing": 0.1}, "contact": {"self_collision": true, "collision_radius": 5}}' >"$tmp/wide_radius.json"
echo '{"cloth": {"folds": 99}}' >"$tmp/folds.json"
expect_refused "scene box size" "colliders: collider 1: the box half extents" run --scene "$tmp/bad_box.json"
expect_refused "scene collider type" "colliders: collider 1: type: unknown collider type 'cone'" run --scene "$tmp/bad_type.json"
expect_refused "scene collider missing" "none.obj" run --scene "$tmp/no_mesh.json" --grid 4
expect_refused "scene radius zero" "contact.collision_radius: must be" run --scene "$tmp/zero_radius.json"
expect_refused "scene radius above the cloth" "larger than the cloth" run --scene "$tmp/wide_radius.json"
expect_refused "scene folds" "cloth.folds: the folds must be in 0..32" run --scene "$tmp/folds.json"
expect_refused "scene then options, collider count" "at most 64 colliders" run --scene "$tmp/contacts.json" \
  $(for i in $(seq 63); do printf -- '--box 0,1,0,1,1,1 '; done)

# Integer options are decimal only, every command's: no octal, hex, sign, space or exponent; empty refused.
for v in 0x10 "" " 5" +5 1e3 5.0 0b11 - 99999999999; do
  expect_refused "frames '$v'" "--frames" run --grid 4 --frames "$v"
done
expect_refused "empty threads" "--threads" run --grid 4 --frames 1 --threads ""
expect_refused "empty threads (=)" "--threads" run --grid 4 --frames 1 --threads=
expect_refused "hex substeps" "--substeps" run --grid 4 --substeps 0x1e
expect_refused "bench hex warmup" "--warmup" bench --backends serial --modes jacobi --grids 4 --warmup 0x2
expect_refused "bench empty frames" "--frames" bench --backends serial --modes jacobi --grids 4 --frames ""
expect_refused "grid hex" "--grid" run --grid 0x10
expect_refused "export every hex" "--every" run --grid 4 --frames 4 --every 0x2 --export-obj "$out/seq"
expect_refused "export every empty" "--every" run --grid 4 --frames 4 --every "" --export-obj "$out/seq"
expect_refused "hex folds" "--folds" run --grid 16 --frames 1 --folds 0x2
expect_refused "empty copies" "--copies" run --grid 4 --frames 1 --copies ""
[ -z "$(ls -A "$out")" ] && ok || bad "refused exports left files behind: $(ls -A "$out")"
# Leading zeros are decimal: 010 is ten frames (base auto-detection read it as eight).
"$bin" run --grid 4 --frames 010 --backend serial --json 2>/dev/null | grep -q '"frames":10,' && ok || bad "--frames 010 is 10"
"$bin" run --grid 4 --frames=-0 --backend serial --json 2>/dev/null | grep -q '"frames":0,' && ok || bad "--frames=-0 is 0"
"$bin" bench --backends serial --modes jacobi --grids 4 --frames 2 --warmup 010 2>/dev/null | grep -q '"warmup":10' &&
  ok || bad "--warmup 010 is 10"
"$bin" run --grid 4 --frames 4 --every 02 --export-obj "$tmp/every" --backend serial --json 2>/dev/null |
  grep -q '"every":2,' && ok || bad "--every 02 is 2"
# Export targets are checked before a frame is simulated (a million frames would take hours).
expect_refused "export obj onto a file, long run" "not a folder" \
  run --grid 300 --frames 1000000 --export-obj "$tmp/small.json"
expect_refused "export usd below a file, long run" "is not a folder" \
  run --grid 300 --frames 1000000 --export-usd "$tmp/small.json/c.usda"
# Scene-file values are echoed escaped too.
printf '{"solve": {"mode": "\\u001b]0;title\\u0007"}}' >"$tmp/escape.json"
expect_refused "escape in a scene file's mode" "unknown mode" run --scene "$tmp/escape.json"
printf '{"\\u001b[2J": 1}' >"$tmp/escape_key.json"
expect_refused "escape in a scene file's key" "unknown key" run --scene "$tmp/escape_key.json"
printf '{"colliders": [{"type": "\\u001b[2J"}]}' >"$tmp/escape_type.json"
expect_refused "escape in a collider type" "unknown collider type" run --scene "$tmp/escape_type.json"
printf '{"colliders": [{"type": "box", "\\u001b[2J": 1}]}' >"$tmp/escape_field.json"
expect_refused "escape in a collider field" "unknown field" run --scene "$tmp/escape_field.json"
# What a message echoes of a value is escaped and cut (expect_refused checks for control bytes).
expect_refused "escape in a mode" "unknown mode" run --mode $'x\e]0;title\a'
expect_refused "escape in a backend" "unknown backend" run --backend $'\e[2J'
expect_refused "escape in a number" "--frames" run --frames $'1\e[2J'
expect_refused "long grid" "--grid" run --grid "$(printf 'x%.0s' $(seq 1 5000))"
[ "$(wc -c <"$tmp/err")" -lt 300 ] && ok || bad "long --grid echoed at length: $(wc -c <"$tmp/err") bytes"

# The view and shot commands where built: their integer options, and output paths checked
# before anything is simulated (a million frames of a 300x300 grid would take hours).
if "$bin" view --help 2>/dev/null | grep -q -- --width; then
  expect_refused "view hex width" "--width" view --width 0x400
  expect_refused "view empty height" "--height" view --height ""
  expect_refused "view screenshot into a missing directory" "cannot write" \
    view --grid 300 --frames 1000000 --screenshot /nonexistent/x.png
  expect_refused "shot out into a missing directory" "cannot write" \
    shot --grid 300 --frames 1000000 --out /nonexistent/x.png
  expect_refused "shot hex size" "--size" shot --size 0x40x30 --out "$tmp/s.png"
  expect_refused "shot hex every" "--every" shot --grid 4 --frames 4 --every 0x2 --out "$tmp/seq/"
  expect_refused "shot sequence below a file, long run" "--out" \
    shot --grid 300 --frames 1000000 --out "$tmp/small.json/seq/"
  expect_refused "shot video below a file, long run" "--video" \
    shot --grid 300 --frames 1000000 --video "$tmp/small.json/v.mp4"
  [ ! -e "$tmp/seq" ] && ok || bad "refused shots made a folder"
  "$bin" shot --grid 4 --frames 1 --backend serial --size 064x048 --out "$tmp/s.png" -q 2>/dev/null &&
    python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); assert struct.unpack(">II", d[16:24]) == (64, 48)' \
      "$tmp/s.png" && ok || bad "shot --size 064x048 is 64x48"
fi

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
