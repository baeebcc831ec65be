"""Drapes the irregular disc mesh over the sphere in every solve mode and plots the mean stretch
error frame by frame (matplotlib): how the modes trade passes for convergence on a mesh.

    python examples/stretch_per_mode.py [--frames 120] [--out stretch_per_mode.png]

Without matplotlib it prints the table instead (pip install matplotlib for the plot).
"""

import argparse
from pathlib import Path

import drape

ROOT = Path(__file__).resolve().parents[1]


def stretch_curves(frames: int, backend: str) -> dict:
    """Mean stretch error after each frame, per mode."""
    scene = drape.Scene.load(ROOT / "assets" / "scenes" / "mesh_on_sphere.json")
    curves = {}
    for mode in ("jacobi", "coloring", "hybrid", "seed"):
        sim = drape.Simulation(scene, backend=backend, mode=mode)
        curve = []
        for _ in range(frames):
            sim.step()
            curve.append(sim.stretch_error()[0])
        curves[mode] = curve
    return curves


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--frames", type=int, default=120)
    p.add_argument("--backend", default="auto")
    p.add_argument("--out", default="stretch_per_mode.png")
    a = p.parse_args()
    curves = stretch_curves(a.frames, a.backend)
    for mode, c in curves.items():
        print(f"{mode:9s} mean stretch error: frame 1 {c[0]:.2e}, frame {len(c)} {c[-1]:.2e}")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("(pip install matplotlib for the plot)")
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    for mode, c in curves.items():
        ax.semilogy(range(1, len(c) + 1), c, label=mode)
    ax.set_xlabel("frame")
    ax.set_ylabel("mean stretch error |l - l0| / l0")
    ax.set_title("disc mesh on the sphere, 30 substeps a frame")
    ax.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
