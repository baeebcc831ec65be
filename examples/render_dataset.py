"""A small image dataset of drapes: random stretch and bending softness, a random tilt of
gravity and a random start height, each simulated and rendered as `drape shot` renders it,
with the parameters and the final positions beside the images.

    python examples/render_dataset.py [--count 16] [--out drape_dataset] [--size 256]

Writes OUT/0000.png, ... and OUT/labels.npz (parameters per image, final positions (count, N, 3)).
"""

import argparse
from pathlib import Path

import numpy as np

import drape


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--count", type=int, default=16)
    p.add_argument("--frames", type=int, default=90)
    p.add_argument("--size", type=int, default=256)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="drape_dataset")
    a = p.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(a.seed)
    base = drape.Scene(cloth={"grid": [32, 32], "spacing": 0.06, "pins": "none"})
    params, finals = [], []
    for i in range(a.count):
        stretch, bending = 10.0 ** rng.uniform(-7, -4), 10.0 ** rng.uniform(-4, -1)
        tilt = rng.uniform(-2.0, 2.0, size=2)
        height = rng.uniform(1.8, 2.6)
        scene = base.replace(**{"compliance.stretch": stretch, "compliance.bending": bending,
                                "gravity": [tilt[0], -10.0, tilt[1]], "cloth.height": height})
        sim = drape.Simulation(scene)
        sim.step(a.frames)
        drape.write_image(str(out / f"{i:04d}.png"), drape.render(sim, a.size, a.size))
        params.append([stretch, bending, tilt[0], tilt[1], height])
        finals.append(sim.positions.copy())  # a view: copied before the next simulation
        print(f"{i:04d}.png stretch {stretch:.1e} bending {bending:.1e} tilt {tilt.round(2)} height {height:.2f}")
    np.savez(out / "labels.npz", params=np.array(params), names=["stretch", "bending", "gx", "gz", "height"],
             positions=np.stack(finals))
    print("wrote", a.count, "images and labels.npz to", out)


if __name__ == "__main__":
    main()
