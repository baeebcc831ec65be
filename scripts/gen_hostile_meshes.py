#!/usr/bin/env python3
"""Generates drape's hostile-but-valid cloth meshes (assets/meshes/stress/). Pure Python, deterministic.

    python3 scripts/gen_hostile_meshes.py [--out assets/meshes/stress] [--seed 20261215]

Every mesh is one the OBJ loader accepts (no triangle below its degeneracy threshold), and each
is built to break a solver in a different way. Every triangle is proper by construction (rows or
rings of points joined by zipper strips, as in gen_meshes.py), but no Delaunay flips are made, so
the thin triangles stay. They are small (at most a few thousand vertices) so the stability tests
drape every one of them in every mode on every backend within seconds.

  zipped_disc   disc of rings with wildly different point counts zipped together: slivers with
                angles far below 1 degree between rings 50 um apart, a hexagonal rim whose
                0.5 m edges span half the cloth, long fans between sparse and dense rings
  slivers       square of columns, every other pair of them 10 um apart: caps (angles near 180
                and 0 degrees) and stretch constraints 10 um long next to 5 cm ones
  needle_fan    rows of 2, 150 and 30 points zipped: needle triangles fanning from two corners,
                edges up to 1.3 m long on a 1 m cloth, a valence near 150 at the corners
  hub1000       polar disc of 500 spokes: 1000 constraints meet at the centre, 0.6 mm ring edges
  mixed_scales  graded grid, cells from 1 mm to 0.3 m (edges 1 mm .. 0.5 m, masses 1e5 apart)
  bowtie_fans   eight fans touching only at shared vertices (non-manifold vertices), tilted out
                of the plane, with a high-valence hub where all of them meet
"""
import argparse
import math
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gen_meshes import orient, zipper  # noqa: E402  (same folder)

DEFAULT_SEED = 20261215


def ring(p, radius, count, phase, jitter_r=0.0, rng=None, scatter=False):
    """Appends `count` points on a circle to p; returns the row [(t, index)] sorted by angle
    t in [0, 1). `scatter` places them at random angles (so some pairs lie microns apart)."""
    row = []
    for i in range(count):
        t = rng.random() if scatter else (i / count + phase) % 1.0
        r = radius + (rng.uniform(-jitter_r, jitter_r) if jitter_r else 0.0)
        a = 2.0 * math.pi * t
        row.append((t, len(p)))
        p.append((r * math.cos(a), r * math.sin(a)))
    row.sort()
    return row


def make_zipped_disc(rng):
    """Rings (radius, count, scattered) zipped in order, inner to outer. Scattered rings put
    points microns apart (needles with angles of hundredths of a degree toward the next ring);
    a few-point ring after a many-point one gives long thin fans. The outer ring is a square
    hexagon whose 0.5 m edges span half the cloth. A zipper triangle joins a chord of one ring
    to a point up to one spacing of the other ring away, so each ring's radius stays below
    the next one's times cos(2 pi / its count): every triangle is proper."""
    p = [(0.0, 0.0)]
    rings = [(0.032, 6, False), (0.064, 50, True), (0.08, 12, False), (0.128, 150, True),
             (0.152, 12, False), (0.208, 200, True), (0.2081, 400, False), (0.24, 14, False),
             (0.5, 6, False)]
    prev = None
    tris = []
    for r, n, scatter in rings:
        row = ring(p, r, n, 0.0 if r == 0.5 else rng.random() / n, rng=rng, scatter=scatter)
        if prev is None:
            for i in range(n):
                tris.append([0, row[i][1], row[(i + 1) % n][1]])
        else:
            zipper(p, prev, row, tris, closed=True)
        prev = row
    # Five fins: a third triangle on an interior edge each. The loader skips them (an edge
    # takes at most two triangles) and says so: a non-manifold input that still loads.
    for t in tris[40:45]:
        tris.append([t[0], t[1], (t[2] + 7) % len(p)])
    return p, tris[:-5], tris[-5:]


def make_slivers(rng):
    """Columns at u = k / 20; after every second column a twin 10 um further on, with a
    different point count, so the strip between them is all caps and slivers."""
    xs, counts = [], []
    for k in range(21):
        xs.append(k / 20.0)
        counts.append(20 + (k * 7) % 13)
        if k % 2 == 0 and k < 20:
            xs.append(k / 20.0 + 1e-5)
            counts.append(17 + (k * 5) % 11)
    cols, p = [], []
    for x, n in zip(xs, counts):
        col = []
        for i in range(n + 1):
            v = i / n
            if 0 < i < n:
                v += rng.uniform(-0.3, 0.3) / n
            col.append((v, len(p)))
            p.append((x, v))
        cols.append(col)
    tris = []
    for a, b in zip(cols, cols[1:]):
        zipper(p, a, b, tris)
    return p, tris


def make_needle_fan(rng):
    """Rows of 2, 150 and 30 points at 0, 0.8 and 1 m: the two corners of the first row fan out
    to half of the second row each (needles up to 1.3 m long, a valence near 150 there)."""
    rows_spec = [(0.0, 2), (0.8, 150), (1.0, 30)]
    p, rows = [], []
    for v, n in rows_spec:
        row = []
        for i in range(n):
            u = i / (n - 1)
            if 0 < i < n - 1:
                u += rng.uniform(-0.2, 0.2) / (n - 1)
            row.append((u, len(p)))
            p.append((v, u))  # (u, v) plane with the rows as columns, as zipper expects
        rows.append(row)
    tris = []
    for a, b in zip(rows, rows[1:]):
        zipper(p, a, b, tris)
    return p, tris


def make_hub(rng, spokes=500, radii=(0.05, 0.2, 0.35, 0.5)):
    """Every ring has `spokes` points, so all spokes meet at the centre: 2 * spokes constraints
    there (a stretch and a bending per first-ring triangle)."""
    p = [(0.0, 0.0)]
    prev = None
    tris = []
    for k, r in enumerate(radii):
        row = ring(p, r, spokes, 0.0, 0.2 * (radii[1] - radii[0]) if 0 < k < len(radii) - 1 else 0.0, rng)
        if prev is None:
            for i in range(spokes):
                tris.append([0, row[i][1], row[(i + 1) % spokes][1]])
        else:
            zipper(p, prev, row, tris, closed=True)
        prev = row
    return p, tris


def make_mixed_scales(rng):
    """Column and row positions grow geometrically from a 1 mm first cell (ratio 1.5, scaled
    to 1 m): cells from 1 x 1 mm to 0.3 x 0.3 m, with 1 mm x 0.3 m needles between."""
    steps = [0.001 * 1.5 ** k for k in range(16)]
    xs = [0.0]
    for s in steps:
        xs.append(xs[-1] + s)
    xs = [x / xs[-1] for x in xs]
    cols = []
    p = []
    for x in xs:
        col = []
        for v in xs:
            col.append((v, len(p)))
            p.append((x, v))
        cols.append(col)
    tris = []
    for i in range(len(xs) - 1):
        for j in range(len(xs) - 1):
            a, b = cols[i][j][1], cols[i + 1][j][1]
            c, d = cols[i + 1][j + 1][1], cols[i][j + 1][1]
            if (i + j) % 2 == 0:
                tris += [[a, b, c], [a, c, d]]
            else:
                tris += [[a, b, d], [b, c, d]]
    return p, tris


def make_bowtie_fans(rng, fans=8, blades=12, rings=4):
    """Eight fans of `blades` triangles around their own centre, each a 60 degree sector of
    a disc whose apex is the shared hub (the origin), placed at angles 45 degrees apart: two
    neighbouring fans share one vertex on their common side, never an edge. Returns 3D points."""
    pts = [(0.0, 0.0, 0.0)]
    tris = []
    shared = {}  # (fan, side) -> the vertex index where fan meets fan + 1 at radius 0.5
    for f in range(fans):
        a0 = 2.0 * math.pi * f / fans
        span = 2.0 * math.pi / fans
        tilt = 0.25 * (1 if f % 2 else -1)  # rise per metre out of the x-z plane
        rows = [[0]]
        for k in range(1, rings + 1):
            r = 0.5 * k / rings
            row = []
            for i in range(blades + 1):
                a = a0 + span * i / blades
                if k == rings and i == 0 and (f, 0) in shared:
                    row.append(shared[(f, 0)])
                    continue
                if k == rings and i == blades and f == fans - 1:
                    row.append(shared[(0, 0)])
                    continue
                rr = r * (1.0 + (rng.uniform(-0.05, 0.05) if 0 < i < blades and k < rings else 0.0))
                # Sides pulled in to the bisector a little so neighbouring fans touch only at
                # the outer corner (the vertex they share) and the hub.
                if (i == 0 or i == blades) and k < rings:
                    a += (0.15 * span / blades) * (1 if i == 0 else -1)
                row.append(len(pts))
                pts.append((rr * math.cos(a), tilt * rr, rr * math.sin(a)))
            if k == rings:
                shared[(f + 1, 0)] = row[-1]
                if f == 0:
                    shared[(0, 0)] = row[0]
            rows.append(row)
        for k in range(1, rings + 1):
            inner, outer = rows[k - 1], rows[k]
            for i in range(blades):
                if k == 1:
                    tris.append([0, outer[i], outer[i + 1]])
                else:
                    tris.append([inner[i], outer[i], outer[i + 1]])
                    tris.append([inner[i], outer[i + 1], inner[i + 1]])
    return pts, tris


def flat_to_3d(p):
    return [(u, 0.0, v) for u, v in p]


def check_flat(name, p, tris):
    for t in tris:
        assert orient(p, *t) > 0, "inverted triangle in " + name


def min_angle_deg(pts, tris):
    best = 180.0
    for t in tris:
        for k in range(3):
            a, b, c = (pts[t[k]], pts[t[(k + 1) % 3]], pts[t[(k + 2) % 3]])
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            nu = math.sqrt(sum(x * x for x in u))
            nv = math.sqrt(sum(x * x for x in v))
            cosang = max(-1.0, min(1.0, sum(u[i] * v[i] for i in range(3)) / (nu * nv)))
            best = min(best, math.degrees(math.acos(cosang)))
    return best


def edge_range(pts, tris):
    lo, hi = 1e9, 0.0
    for t in tris:
        for k in range(3):
            a, b = pts[t[k]], pts[t[(k + 1) % 3]]
            d = math.sqrt(sum((a[i] - b[i]) ** 2 for i in range(3)))
            lo, hi = min(lo, d), max(hi, d)
    return lo, hi


def write_obj(path, name, description, pts, tris, seed):
    with open(path, "w", newline="\n") as f:
        f.write("# drape cloth mesh '%s': %s\n" % (name, description))
        f.write("# made by: python3 scripts/gen_hostile_meshes.py --seed %d (do not edit by hand)\n" % seed)
        f.write("# %d vertices, %d triangles\n" % (len(pts), len(tris)))
        for x, y, z in pts:
            f.write("v %.9g %.9g %.9g\n" % (x, y, z))
        # Counter-clockwise in (u, v) = (x, z) faces -y, so corners are written reversed.
        for a, b, c in tris:
            f.write("f %d %d %d\n" % (a + 1, c + 1, b + 1))


MESHES = [
    ("zipped_disc", "disc of rings with mismatched counts zipped together, rings 50 um apart, square rim",
     make_zipped_disc, True),
    ("slivers", "1 m square of columns with 10 um twins: caps and slivers", make_slivers, True),
    ("needle_fan", "rows of 2, 150 and 30 points zipped: needles, 1.3 m edges", make_needle_fan, True),
    ("hub1000", "polar disc of 500 spokes: 1000 constraints at the centre", make_hub, True),
    ("mixed_scales", "graded grid, cells from 1 mm to 0.3 m", make_mixed_scales, True),
    ("bowtie_fans", "eight tilted fans sharing only vertices (non-manifold vertices)", make_bowtie_fans, False),
]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "assets", "meshes", "stress"))
    ap.add_argument("--seed", type=int, default=DEFAULT_SEED)
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    for i, (name, desc, make, flat) in enumerate(MESHES):
        rng = random.Random(args.seed * 1000 + i)
        made = make(rng)
        p, tris, extra = made if len(made) == 3 else (made[0], made[1], [])
        if flat:
            check_flat(name, p, tris)
            pts = flat_to_3d(p)
        else:
            pts = p
        write_obj(os.path.join(args.out, name + ".obj"), name, desc, pts, tris + extra, args.seed)
        lo, hi = edge_range(pts, tris)
        print("%-13s %5d vertices %5d triangles, min angle %.4f deg, edges %.2g..%.2g m"
              % (name, len(pts), len(tris), min_angle_deg(pts, tris), lo, hi))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
