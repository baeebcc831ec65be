"""A sweep on Ray: the flag scene at three stretch compliances in two modes (6 runs, one core
each on a local Ray, or on the cluster RAY_ADDRESS names), then the summary table.

    python examples/sweep_compliance.py [--frames 120] [--out flag_sweep]

Run it again: the finished runs are skipped. Needs Ray (pip install .[ray]).
"""

import argparse
from pathlib import Path

import drape

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=120)
    p.add_argument("--out", default="flag_sweep")
    a = p.parse_args()
    rows = drape.sweep(ROOT / "assets" / "scenes" / "flag.json",
                       {"compliance.stretch": [0.0, 1e-6, 1e-4], "solve.mode": ["jacobi", "hybrid"]},
                       frames=a.frames, out=a.out)
    print(f"{'stretch compliance':>18} {'mode':>7} {'stretch err mean':>16} {'min y':>7} {'ms/frame':>8}  status")
    for r in rows:
        print(f"{r['compliance.stretch']:18.0e} {r['solve.mode']:>7} {r['stretch_error_mean']:16.2e} "
              f"{r['min_y']:7.3f} {r['ms_per_frame']:8.2f}  {r['status']}")
    print("reports in", Path(a.out) / "runs", "; table in", Path(a.out) / "summary.csv")


if __name__ == "__main__":
    main()
