#!/usr/bin/env bash
# The default scene stays draped: drape run with the default contact parameters, 600 frames
# (10 s), on the default CPU scene (a 5 m cloth of 5 cm cells) and on the smaller cloths the
# viewer offers (3 m and 2 m of 5 cm cells: with the lecture's friction 0.01 they slide off the
# sphere): at least 1% of the particles stay on the sphere's top (above y = 1.9 m; its top is at
# 2.0 m) and the cloth's mean height stays above half a metre. Needs DRAPE_BIN and python3.
set -u
bin=${DRAPE_BIN:?DRAPE_BIN must point at the drape executable}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
for cloth in "" "--grid 60 --spacing 0.05" "--grid 40 --spacing 0.05"; do
  dir="$tmp/obj$RANDOM"
  # shellcheck disable=SC2086
  "$bin" run $cloth --backend serial --frames 600 --export-obj "$dir" --every 600 --json -q >"$tmp/r.json" 2>"$tmp/err" ||
    { echo "FAIL: drape run $cloth: $(cat "$tmp/err")"; fail=1; continue; }
  python3 - "$tmp/r.json" "$dir/cloth_0600.obj" "${cloth:-the default CPU scene}" <<'PY' || fail=1
import json, sys
r = json.load(open(sys.argv[1]))
ys = [float(l.split()[2]) for l in open(sys.argv[2]) if l.startswith("v ")]
on_top = sum(y > 1.9 for y in ys) / len(ys)
ok = on_top >= 0.01 and r["mean_y"] > 0.5
print(("ok  " if ok else "FAIL") + f" {sys.argv[3]}: {on_top:.2%} of the particles on the sphere's top, mean_y {r['mean_y']:.2f} m"
      f" (friction {r['scene_file']['contact']['friction']}, thickness {r['scene_file']['contact']['thickness']})")
sys.exit(0 if ok else 1)
PY
done
exit $fail
