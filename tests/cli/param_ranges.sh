#!/usr/bin/env bash
# Every numeric parameter of the table (`drape params --json`) given just outside its range, on
# the command line and in a scene file: exit 2, one line on stderr naming the option or key and
# the range, nothing on stdout. Needs DRAPE_BIN (set by CTest) and python3.
set -u
bin=${DRAPE_BIN:?DRAPE_BIN must point at the drape executable}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$bin" params --json >"$tmp/params.json" || { echo "FAIL: drape params --json"; exit 1; }
python3 - "$bin" "$tmp" <<'PY'
import json, subprocess, sys
bin, tmp = sys.argv[1], sys.argv[2]
table = json.load(open(f"{tmp}/params.json"))
fails, checked = [], 0

def outside(p):
    """A value just outside p's range, or None where no bound can be crossed."""
    lo, hi = p["lo"], p["hi"]
    if p["kind"] == "vec3":
        return [2 * hi + 1, 0, 0]
    if p["kind"] not in ("float", "int"):
        return None
    whole = p["kind"] == "int"
    if hi is not None and not (whole and hi >= 2**31 - 1):
        return int(hi) + 1 if whole else 2 * hi + 1
    if lo is not None:
        return (int(lo) - 1 if whole else (lo if p["lo_open"] else lo - 1))
    return None

def refused(what, args, needles):
    global checked
    r = subprocess.run([bin, *args], capture_output=True, text=True, stdin=subprocess.DEVNULL)
    lines = [l for l in r.stderr.splitlines() if l]
    checked += 1
    if r.returncode != 2 or len(lines) != 1 or r.stdout or not all(n in lines[0] for n in needles):
        fails.append(f"{what}: exit {r.returncode}, stderr {r.stderr!r}, want exit 2 and one line with {needles}")

for p in table:
    bad = outside(p)
    if bad is None:
        continue
    text = ",".join(str(v) for v in bad) if isinstance(bad, list) else str(bad)
    if p["cli"] == "value":
        refused(p["flag"], ["run", "--grid", "4", "--frames", "0", "--backend", "serial", f"{p['flag']}={text}"],
                [p["flag"] + ": ", p["range"]])
    group, _, leaf = p["key"].partition(".")
    doc = {group: {leaf: bad}} if leaf else {group: bad}
    if p["mesh_only"]:
        doc[group]["mesh"] = "cloth.obj"  # refused before the mesh is read
    with open(f"{tmp}/scene.json", "w") as f:
        json.dump(doc, f)
    refused(p["key"], ["run", "--scene", f"{tmp}/scene.json", "--frames", "0", "--backend", "serial"],
            [p["key"] + ": ", p["range"]])

for f in fails:
    print("FAIL:", f)
print(f"{checked - len(fails)} passed, {len(fails)} failed")
sys.exit(1 if fails or checked < 40 else 0)
PY
