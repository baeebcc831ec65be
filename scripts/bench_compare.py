#!/usr/bin/env python3
"""Times two drape binaries side by side: for every grid x mode x backend, `drape bench` of
the old binary, then of the new one, in turn (so drift of a shared machine hits both alike),
and prints a Markdown table of median ms/frame, constraint solves per second and the ratio.

  scripts/bench_compare.py OLD_DRAPE NEW_DRAPE [--grids 100,500] [--frames 60] [--rounds 1]

With --rounds N each cell is measured N times (ABAB...) and the median of the N medians is
reported. Every line of `drape bench` output goes to --log as it arrives.
"""
import argparse
import json
import statistics
import subprocess
import sys


def bench(binary, backend, mode, grid, frames, extra):
    cmd = [binary, "bench", "--backends", backend, "--modes", mode, "--grids", grid,
           "--frames", str(frames)] + extra
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--grids", default="100,500")
    ap.add_argument("--modes", default="jacobi,coloring,hybrid,seed")
    ap.add_argument("--backends", default="serial,omp")
    ap.add_argument("--frames", type=int, default=60)
    ap.add_argument("--rounds", type=int, default=1)
    ap.add_argument("--log", default="/dev/null")
    ap.add_argument("extra", nargs="*", help="more `drape bench` options (after --)")
    a = ap.parse_args()
    rows = []
    with open(a.log, "a") as log:
        for grid in a.grids.split(","):
            for mode in a.modes.split(","):
                for backend in a.backends.split(","):
                    res = {"old": [], "new": []}
                    for _ in range(a.rounds):
                        for which in ("old", "new"):
                            r = bench(getattr(a, which), backend, mode, grid, a.frames, a.extra)
                            log.write(json.dumps({"which": which, **r}) + "\n")
                            log.flush()
                            res[which].append(r)
                    old_ms = statistics.median(r["ms_per_frame"] for r in res["old"])
                    new_ms = statistics.median(r["ms_per_frame"] for r in res["new"])
                    if res["old"][0]["state_hash"] != res["new"][0]["state_hash"]:
                        print(f"warning: {grid} {mode} {backend}: state hashes differ", file=sys.stderr)
                    solves = res["new"][0]["constraints"] * res["new"][0]["substeps"]
                    rows.append((grid, mode, backend, old_ms, new_ms, solves,
                                 res["new"][-1]["threads"]))
                    print(f"{grid} {mode} {backend}: {old_ms:.2f} -> {new_ms:.2f} ms", file=sys.stderr)
    print("| grid | mode | backend | old ms/frame | new ms/frame | speed-up | old M solves/s | new M solves/s |")
    print("|---|---|---|---|---|---|---|---|")
    for grid, mode, backend, old_ms, new_ms, solves, threads in rows:
        print(f"| {grid} | {mode} | {backend} | {old_ms:.2f} | {new_ms:.2f} | {old_ms / new_ms:.2f}x | "
              f"{solves / old_ms / 1e3:.0f} | {solves / new_ms / 1e3:.0f} |")


if __name__ == "__main__":
    main()
