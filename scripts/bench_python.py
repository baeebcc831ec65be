#!/usr/bin/env python3
"""What stepping from Python costs next to the CLI (docs/BENCHMARKS.md, "Python module").

  scripts/bench_python.py frames --grid 500 --spacing 0.01 --frames 20 --rounds 5
  scripts/bench_python.py overhead --calls 20000

`frames`: the wall time per frame of `drape run --frames F` and of the same run from Python
(Simulation.step(F) then report()), each as (T(F) - T(0)) / F over whole processes, so start-up,
imports, building the cloth and the report cancel out; rounds alternate CLI and Python (drift of
a shared machine hits both alike); prints the medians and their ratio.
`overhead`: a one-particle-row cloth (a 1x1 grid, 1 substep), where a frame is almost no work:
the wall time of one `sim.step()` call against a frame inside `sim.step(N)` (the C++ loop, no
Python between frames) and a frame of `drape run --frames N`.
Run with PYTHONPATH=build/python (or an installed drape) and DRAPE_BIN=build/app/drape.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time
import timeit

DRAPE = os.environ.get("DRAPE_BIN", "build/app/drape")
PY_RUN = """
import sys, drape
g, s, f, b = int(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
sim = drape.Simulation(drape.Scene(cloth={"grid": [g, g], "spacing": s}), backend=b)
sim.step(f)
sim.report()
"""


def wall(cmd):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def frames(a):
    cli = lambda f: [DRAPE, "run", "--grid", str(a.grid), "--spacing", str(a.spacing), "--backend", a.backend,
                     "--frames", str(f), "-q", "--json"]
    py = lambda f: [sys.executable, "-c", PY_RUN, str(a.grid), str(a.spacing), str(f), a.backend]
    per_cli, per_py = [], []
    for r in range(a.rounds):
        per_cli.append((wall(cli(a.frames)) - wall(cli(0))) / a.frames * 1e3)
        per_py.append((wall(py(a.frames)) - wall(py(0))) / a.frames * 1e3)
        print(f"round {r + 1}: CLI {per_cli[-1]:.2f} ms/frame, Python {per_py[-1]:.2f} ms/frame", file=sys.stderr)
    c, p = statistics.median(per_cli), statistics.median(per_py)
    ratios = [y / x for x, y in zip(per_cli, per_py)]
    print(f"{a.grid}x{a.grid} ({a.backend}, {a.frames} frames, {a.rounds} rounds): CLI {c:.2f} ms/frame, "
          f"Python {p:.2f} ms/frame, Python / CLI median {statistics.median(ratios):.3f} "
          f"(min {min(ratios):.3f}, max {max(ratios):.3f})")


def overhead(a):
    import drape

    sim = drape.Simulation(drape.Scene(cloth={"grid": [1, 1], "spacing": 0.1}, step={"substeps": 1}),
                           backend="serial")
    sim.step(1000)
    call = min(timeit.repeat(sim.step, number=a.calls, repeat=5)) / a.calls * 1e6
    loop = min(timeit.repeat(lambda: sim.step(a.calls), number=1, repeat=5)) / a.calls * 1e6
    cli = [DRAPE, "run", "--grid", "1", "--spacing", "0.1", "--substeps", "1", "--backend", "serial", "-q", "--json"]
    per_cli = statistics.median((wall(cli + ["--frames", str(a.calls)]) - wall(cli + ["--frames", "0"])) / a.calls * 1e6
                                for _ in range(5))
    print(f"one-frame step on a 1x1 grid, 1 substep: sim.step() {call:.2f} us a call; a frame inside "
          f"sim.step({a.calls}) {loop:.2f} us; a frame of drape run {per_cli:.2f} us; Python's part of a call "
          f"{call - loop:.2f} us")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="what", required=True)
    f = sub.add_parser("frames")
    f.add_argument("--grid", type=int, default=100)
    f.add_argument("--spacing", type=float, default=0.05)
    f.add_argument("--frames", type=int, default=100)
    f.add_argument("--backend", default="omp")
    f.add_argument("--rounds", type=int, default=5)
    o = sub.add_parser("overhead")
    o.add_argument("--calls", type=int, default=20000)
    a = p.parse_args()
    frames(a) if a.what == "frames" else overhead(a)


if __name__ == "__main__":
    main()
