#!/usr/bin/env python3
"""Generates drape's cloth meshes (assets/meshes/*.obj). Pure Python, deterministic.

    python3 scripts/gen_meshes.py [--out assets/meshes] [--seed 20261214]

Each mesh starts as a structured triangulation of jittered points (rows or rings of points
joined by "zipper" strips, so every triangle is valid by construction), then Lawson edge flips
make it Delaunay. The meshes lie flat in the x-z plane (y = 0), front (counter-clockwise
winding) facing +y, about 1 m across; drape scales and places them over the sphere.

  square_jitter  irregular Delaunay triangulation of a square (jittered grid points)
  disc           round tablecloth: rings of points with random phases
  flag_strip     flag with a strip refined 4x across it: valence jumps where densities meet
  stress/fan_disc  polar tablecloth whose 48 spokes meet at the centre: one vertex of valence 48
                 (96 constraints), where the plain Jacobi sum diverges (docs/BENCHMARKS.md)
"""
import argparse
import math
import os
import random
import sys

DEFAULT_SEED = 20261214


def orient(p, a, b, c):
    """Twice the signed area of (a, b, c) in the (u, v) plane; > 0 when counter-clockwise."""
    (ax, ay), (bx, by), (cx, cy) = p[a], p[b], p[c]
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


def in_circle(p, a, b, c, d):
    """> 0 when d lies inside the circumcircle of the counter-clockwise triangle (a, b, c)."""
    ax, ay = p[a][0] - p[d][0], p[a][1] - p[d][1]
    bx, by = p[b][0] - p[d][0], p[b][1] - p[d][1]
    cx, cy = p[c][0] - p[d][0], p[c][1] - p[d][1]
    return ((ax * ax + ay * ay) * (bx * cy - cx * by) - (bx * bx + by * by) * (ax * cy - cx * ay)
            + (cx * cx + cy * cy) * (ax * by - bx * ay))


def zipper(p, lower, upper, tris, closed=False):
    """Triangulates the strip between two point rows, each ordered by increasing parameter
    (`lower` below `upper` in v, or inner / outer rings when closed). Rows are lists of
    (parameter, index); the parameter runs over [0, 1] (or one turn when closed)."""
    i = j = 0
    m, n = len(lower), len(upper)
    steps = (m + n) if closed else (m + n - 2)
    for _ in range(steps):
        li, lj = lower[i % m], upper[j % n]
        ti = lower[(i + 1) % m][0] + (1.0 if closed and i + 1 >= m else 0.0)
        tj = upper[(j + 1) % n][0] + (1.0 if closed and j + 1 >= n else 0.0)
        advance_lower = (j >= (n if closed else n - 1)) or (i < (m if closed else m - 1) and ti <= tj)
        # With u across the rows (or the radius) and v along them (or the angle), these
        # corner orders are counter-clockwise; write_obj asserts it for every triangle.
        if advance_lower:
            tris.append([li[1], lj[1], lower[(i + 1) % m][1]])
            i += 1
        else:
            tris.append([li[1], lj[1], upper[(j + 1) % n][1]])
            j += 1


def delaunay_flips(p, tris):
    """Lawson flips until every interior edge is locally Delaunay (boundary edges stay)."""
    edge = {}
    for t, (a, b, c) in enumerate(tris):
        for u, v in ((a, b), (b, c), (c, a)):
            edge[(u, v)] = t
    stack = list(edge.keys())
    flips = 0
    while stack:
        a, b = stack.pop()
        t1, t2 = edge.get((a, b)), edge.get((b, a))
        if t1 is None or t2 is None:
            continue
        c = next(x for x in tris[t1] if x != a and x != b)
        d = next(x for x in tris[t2] if x != a and x != b)
        scale = max(abs(orient(p, a, b, c)), abs(orient(p, b, a, d)))
        if in_circle(p, a, b, c, d) <= 1e-9 * scale * scale:
            continue
        if orient(p, a, d, c) <= 1e-12 or orient(p, d, b, c) <= 1e-12:
            continue  # quad not strictly convex: flipping would fold it
        for u, v in ((a, b), (b, c), (c, a), (b, a), (a, d), (d, b)):
            edge.pop((u, v), None)
        tris[t1], tris[t2] = [a, d, c], [d, b, c]
        for t in (t1, t2):
            x, y, z = tris[t]
            for u, v in ((x, y), (y, z), (z, x)):
                edge[(u, v)] = t
        stack.extend([(a, d), (d, b), (b, c), (c, a)])
        flips += 1
    return flips


def jitter(rng, r):
    """A random offset uniform in the disc of radius r."""
    ang = rng.uniform(0.0, 2.0 * math.pi)
    rad = r * math.sqrt(rng.random())
    return rad * math.cos(ang), rad * math.sin(ang)


def rows_mesh(rng, xs, v_count, jit):
    """Columns at u = xs[k], each with v_count(k) points over v in [0, 1]; interior points
    jittered by `jit` times the local spacing, boundary points only along the boundary."""
    p, cols = [], []
    for k, x in enumerate(xs):
        n = v_count(k)
        du = min(xs[k] - xs[k - 1] if k > 0 else 1.0, xs[k + 1] - xs[k] if k + 1 < len(xs) else 1.0)
        col = []
        for i in range(n + 1):
            t = i / n
            u, v = x, t
            h = min(du, 1.0 / n)
            edge_u, edge_v = k in (0, len(xs) - 1), i in (0, n)
            if not edge_u and not edge_v:
                ou, ov = jitter(rng, jit * h)
                u, v = u + ou, v + ov
            elif edge_u and not edge_v:
                v += rng.uniform(-jit, jit) / n
            elif edge_v and not edge_u:
                u += rng.uniform(-jit, jit) * du
            col.append((v, len(p)))
            p.append((u, v))
        cols.append(col)
    tris = []
    for k in range(len(xs) - 1):
        zipper(p, cols[k], cols[k + 1], tris)
    return p, tris


def make_square(rng, n=80):
    xs = [k / n for k in range(n + 1)]
    return rows_mesh(rng, xs, lambda k: n, 0.3)


def make_flag(rng, h=1.0 / 40, width=1.5, strip=(0.6, 0.9), refine=4):
    """Columns at spacing h, refined `refine` x inside the strip, through two grading steps."""
    xs, x = [0.0], 0.0
    while x < width - 0.5 * h:
        mid = x + 0.5 * h
        if strip[0] <= mid <= strip[1]:
            step = h / refine
        elif strip[0] - h <= mid <= strip[1] + h:
            step = h / 2
        else:
            step = h
        x += step
        xs.append(x)
    xs = [v * width / x for v in xs]  # stretch the last few columns to end at `width`
    base = round(1.0 / h)

    def count(k):
        left = xs[k] - xs[k - 1] if k > 0 else xs[1] - xs[0]
        right = xs[k + 1] - xs[k] if k + 1 < len(xs) else left
        return max(1, round(base * h / min(left, right)))

    p, tris = rows_mesh(rng, [x / width for x in xs], count, 0.25)
    return [(u * width, v) for u, v in p], tris


def make_disc(rng, rings=50):
    """Ring k has 6k points at radius k/rings with a random phase; ring 0 is the centre."""
    p = [(0.0, 0.0)]
    prev = [(0.0, 0)]
    tris = []
    for k in range(1, rings + 1):
        n = 6 * k
        phase = rng.random() / n
        ring = []
        for i in range(n):
            t = (i / n + phase) % 1.0
            r = k / rings
            if k < rings:
                r += rng.uniform(-0.2, 0.2) / rings
            ring.append((t, len(p)))
            p.append((0.5 * r * math.cos(2 * math.pi * t), 0.5 * r * math.sin(2 * math.pi * t)))
        ring.sort()
        if k == 1:
            for i in range(n):
                tris.append([0, ring[i][1], ring[(i + 1) % n][1]])
        else:
            zipper(p, prev, ring, tris, closed=True)
        prev = ring
    return p, tris


def make_fan_disc(rng, spokes=48, rings=40):
    """Polar tablecloth: every ring has `spokes` points, so all spokes meet at the centre
    (valence `spokes` there): the extreme case for coloring, its lower bound set by one vertex."""
    p = [(0.0, 0.0)]
    prev = None
    tris = []
    for k in range(1, rings + 1):
        ring = []
        for i in range(spokes):
            t = i / spokes
            r = k / rings
            if k < rings:
                r += rng.uniform(-0.15, 0.15) / rings
            ring.append((t, len(p)))
            p.append((0.5 * r * math.cos(2 * math.pi * t), 0.5 * r * math.sin(2 * math.pi * t)))
        if prev is None:
            for i in range(spokes):
                tris.append([0, ring[i][1], ring[(i + 1) % spokes][1]])
        else:
            zipper(p, prev, ring, tris, closed=True)
        prev = ring
    return p, tris


def valence_stats(nv, tris):
    edges = set()
    for a, b, c in tris:
        for u, v in ((a, b), (b, c), (c, a)):
            edges.add((min(u, v), max(u, v)))
    val = [0] * nv
    for u, v in edges:
        val[u] += 1
        val[v] += 1
    return min(val), max(val), len(edges)


def write_obj(path, name, description, p, tris, seed):
    for t in tris:
        assert orient(p, *t) > 0, "inverted triangle in " + name
    with open(path, "w", newline="\n") as f:
        f.write("# drape cloth mesh '%s': %s\n" % (name, description))
        f.write("# made by: python3 scripts/gen_meshes.py --seed %d (do not edit by hand)\n" % seed)
        f.write("# %d vertices, %d triangles, lying in the x-z plane, front facing +y\n" % (len(p), len(tris)))
        for u, v in p:
            f.write("v %.6f 0 %.6f\n" % (u, v))
        # (u, v) -> (x, z): counter-clockwise in (u, v) faces -y, so corners are written reversed.
        for a, b, c in tris:
            f.write("f %d %d %d\n" % (a + 1, c + 1, b + 1))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "assets", "meshes"))
    ap.add_argument("--seed", type=int, default=DEFAULT_SEED)
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    # (folder under --out, name, description, builder). stress/ holds meshes beyond what every
    # mode handles (assets/meshes/*.obj is what the tests drape in every mode).
    meshes = [
        ("", "square_jitter", "irregular Delaunay triangulation of a 1 m square, jittered 81x81 points",
         make_square),
        ("", "disc", "round tablecloth, 51 rings of points with random phases", make_disc),
        ("", "flag_strip", "1.5 x 1 m flag with a strip refined 4x (x in 0.6..0.9), Delaunay", make_flag),
        ("stress", "fan_disc", "polar tablecloth, 48 spokes meeting at the centre (not Delaunay)", make_fan_disc),
    ]
    for i, (sub, name, desc, make) in enumerate(meshes):
        rng = random.Random(args.seed * 1000 + i)
        p, tris = make(rng)
        flips = delaunay_flips(p, tris) if name != "fan_disc" else 0
        lo, hi, ne = valence_stats(len(p), tris)
        os.makedirs(os.path.join(args.out, sub), exist_ok=True)
        write_obj(os.path.join(args.out, sub, name + ".obj"), name, desc, p, tris, args.seed)
        print("%-21s %6d vertices %6d triangles %6d edges, valence %d..%d, %d Delaunay flips"
              % (os.path.join(sub, name), len(p), len(tris), ne, lo, hi, flips))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
