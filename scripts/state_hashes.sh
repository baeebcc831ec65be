#!/usr/bin/env bash
# Prints one line per run of a fixed matrix of `drape run --json` runs: the run's arguments and
# its state_hash. Two builds give the same bits when their outputs are equal:
#
#   scripts/state_hashes.sh build/app/drape >before.txt
#   scripts/state_hashes.sh other/app/drape >after.txt && diff before.txt after.txt
#
# The matrix: every mode on serial, the scalar reference where the build has it, omp at 1, 2
# and 4 threads; a grid, every asset mesh (stress meshes included), the contact scenes
# (self-collision, folds, copies, each collider kind) and every scene in assets/scenes/.
# FRAMES (default 20) sets the frames of each run; BACKENDS the backend list; ONLY (a regex)
# keeps the scenes it matches.
set -uo pipefail
DRAPE="${1:?usage: state_hashes.sh path/to/drape}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FRAMES="${FRAMES:-20}"
MODES="$("$DRAPE" run --help 2>&1 | grep -oE 'jacobi, [a-z, ]+ or [a-z]+' | head -1 | sed 's/ or /, /; s/,//g')"
[ -n "$MODES" ] || MODES="jacobi coloring hybrid seed"
BACKENDS="${BACKENDS:-serial omp:1 omp:2 omp:4}"

scenes=(
    "--grid 24 --spacing 0.05"
    "--grid 30x20 --spacing 0.04 --pins corners"
    "--mesh $ROOT/assets/meshes/disc.obj --pins corners"
    "--mesh $ROOT/assets/meshes/square_jitter.obj"
    "--mesh $ROOT/assets/meshes/flag_strip.obj --pins corners"
    "--grid 20 --spacing 0.03 --folds 2 --fold-gap 0.08 --no-sphere --self-collision"
    "--grid 16 --spacing 0.06 --copies 2 --self-collision --friction 0.3"
    "--grid 20 --spacing 0.05 --box 0,2.0,0,0.4,0.1,0.4,0,20,0 --capsule -0.5,2.05,0,0.5,2.05,0,0.1 --no-sphere"
    "--grid 20 --spacing 0.03 --collider $ROOT/assets/colliders/table.obj --no-sphere --friction 0.3 --thickness 0.01"
)
for m in "$ROOT"/assets/meshes/stress/*.obj; do scenes+=("--mesh $m"); done
for s in "$ROOT"/assets/scenes/*.json; do scenes+=("--scene $s"); done

for scene in "${scenes[@]}"; do
    [[ -z "${ONLY:-}" || "$scene" =~ $ONLY ]] || continue
    for mode in $MODES; do
        for b in $BACKENDS; do
            args="--backend ${b%%:*}"
            [[ "$b" == *:* ]] && args+=" --threads ${b#*:}"
            out=$("$DRAPE" run $scene $args --mode "$mode" --frames "$FRAMES" --json --quiet 2>/tmp/state_hashes.err)
            hash=$(printf '%s' "$out" | python3 -c 'import json,sys
try: print(json.load(sys.stdin)["state_hash"])
except Exception: print("ERROR")' 2>/dev/null)
            [ "$hash" = ERROR ] && hash="ERROR: $(tail -1 /tmp/state_hashes.err | cut -c1-120)"
            echo "${scene//$ROOT\//} --mode $mode $args: $hash"
        done
    done
done
