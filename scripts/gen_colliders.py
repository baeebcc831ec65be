#!/usr/bin/env python3
"""Generates drape's collider meshes (assets/colliders/*.obj). Pure Python, deterministic.

    python3 scripts/gen_colliders.py [--out assets/colliders]

Every mesh is a closed, consistently oriented (counter-clockwise seen from outside) triangle
surface, as drape's collider loader requires; coordinates in metres, y up, standing on y = 0.

  table  a table (1.0 x 0.7 m top at 0.7-0.76 m, four 6 cm legs): the boundary of a union of
         boxes on one rectilinear grid, so every edge is shared by exactly two faces
  torus  a ring lying flat (radii 0.35 and 0.12 m, 48 x 24 segments), its centre at y = 0.12:
         a surface with a hole, where inside is not just "below the top"
  rocks  a pile of three stone blocks (0.8 m across, 0.5 m high): two lean apart from the edge
         they share on the ground and the third lies on the left one's top edge, so two edges
         belong to four faces (non-manifold), as in many scanned and game assets; each block
         is closed and counter-clockwise from outside
"""
import argparse
import math
import os
import sys


def box_union_surface(xs, ys, zs, solid):
    """Boundary of the solid cells of the rectilinear grid xs x ys x zs. `solid(i, j, k)` says
    whether cell (i, j, k) is filled. Returns (vertices, triangles), outward-facing."""
    nx, ny, nz = len(xs) - 1, len(ys) - 1, len(zs) - 1

    def filled(i, j, k):
        return 0 <= i < nx and 0 <= j < ny and 0 <= k < nz and solid(i, j, k)

    index = {}
    verts = []

    def vid(i, j, k):
        key = (i, j, k)
        if key not in index:
            index[key] = len(verts) + 1
            verts.append((xs[i], ys[j], zs[k]))
        return index[key]

    tris = []
    for i in range(nx):
        for j in range(ny):
            for k in range(nz):
                if not filled(i, j, k):
                    continue
                # Each face: neighbour offset and its four corners, counter-clockwise seen
                # from outside (along the offset).
                faces = [
                    ((-1, 0, 0), [(i, j, k), (i, j, k + 1), (i, j + 1, k + 1), (i, j + 1, k)]),
                    ((1, 0, 0), [(i + 1, j, k), (i + 1, j + 1, k), (i + 1, j + 1, k + 1), (i + 1, j, k + 1)]),
                    ((0, -1, 0), [(i, j, k), (i + 1, j, k), (i + 1, j, k + 1), (i, j, k + 1)]),
                    ((0, 1, 0), [(i, j + 1, k), (i, j + 1, k + 1), (i + 1, j + 1, k + 1), (i + 1, j + 1, k)]),
                    ((0, 0, -1), [(i, j, k), (i, j + 1, k), (i + 1, j + 1, k), (i + 1, j, k)]),
                    ((0, 0, 1), [(i, j, k + 1), (i + 1, j, k + 1), (i + 1, j + 1, k + 1), (i, j + 1, k + 1)]),
                ]
                for (di, dj, dk), quad in faces:
                    if filled(i + di, j + dj, k + dk):
                        continue
                    a, b, c, d = (vid(*q) for q in quad)
                    tris.append((a, b, c))
                    tris.append((a, c, d))
    return verts, tris


def table():
    xs = [-0.5, -0.44, 0.44, 0.5]
    ys = [0.0, 0.7, 0.76]
    zs = [-0.35, -0.29, 0.29, 0.35]

    def solid(i, j, k):
        return j == 1 or (i != 1 and k != 1)  # the top, and the four corner columns below it

    return box_union_surface(xs, ys, zs, solid)


def torus(major=0.35, minor=0.12, nu=48, nv=24):
    verts, tris = [], []
    for i in range(nu):
        u = 2.0 * math.pi * i / nu
        for j in range(nv):
            v = 2.0 * math.pi * j / nv
            r = major + minor * math.cos(v)
            verts.append((r * math.cos(u), minor + minor * math.sin(v), r * math.sin(u)))
    for i in range(nu):
        for j in range(nv):
            a = i * nv + j + 1
            b = ((i + 1) % nu) * nv + j + 1
            c = ((i + 1) % nu) * nv + (j + 1) % nv + 1
            d = i * nv + (j + 1) % nv + 1
            tris.append((a, d, c))
            tris.append((a, c, b))
    return verts, tris


# The faces of a hexahedron whose corners run (x-, y-, z-), (x+, y-, z-), (x+, y+, z-),
# (x-, y+, z-), then the same at z+: counter-clockwise seen from outside.
HEX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (2, 3, 7, 6), (0, 4, 7, 3), (1, 2, 6, 5)]


def rocks():
    """Three irregular blocks as eight corners each; shared corners are the same vertex."""
    a = [(-0.45, 0.0, -0.25), (0.0, 0.0, -0.25), (-0.05, 0.32, -0.22), (-0.41, 0.30, -0.20),
         (-0.43, 0.0, 0.24), (0.0, 0.0, 0.25), (-0.05, 0.32, 0.20), (-0.38, 0.33, 0.21)]
    b = [a[1], (0.40, 0.0, -0.23), (0.35, 0.27, -0.20), (0.06, 0.28, -0.21),
         a[5], (0.38, 0.0, 0.26), (0.36, 0.26, 0.22), (0.07, 0.27, 0.20)]
    c = [a[2], (0.30, 0.29, -0.18), (0.26, 0.50, -0.15), (-0.02, 0.47, -0.17),
         a[6], (0.31, 0.30, 0.19), (0.24, 0.49, 0.16), (0.0, 0.51, 0.18)]
    verts, index, pieces = [], {}, []
    for block in (a, b, c):
        ids = []
        for p in block:
            if p not in index:
                index[p] = len(verts) + 1
                verts.append(p)
            ids.append(index[p])
        tris = []
        for q in HEX_FACES:
            tris.append((ids[q[0]], ids[q[1]], ids[q[2]]))
            tris.append((ids[q[0]], ids[q[2]], ids[q[3]]))
        pieces.append(tris)
    return verts, pieces


def check_closed(tris):
    """Every directed edge once and its reverse once: closed and consistently oriented."""
    edges = {}
    for t in tris:
        for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            edges[e] = edges.get(e, 0) + 1
    for (a, b), n in edges.items():
        if n != 1 or edges.get((b, a)) != 1:
            raise SystemExit(f"generated mesh is not closed and oriented at edge {a}-{b}")


def signed_volume(verts, tris):
    v = 0.0
    for a, b, c in tris:
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = verts[a - 1], verts[b - 1], verts[c - 1]
        v += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6.0
    return v


def write_obj(path, name, verts, pieces):
    """`pieces`: lists of triangles, each closed and outward on its own."""
    for tris in pieces:
        check_closed(tris)
        if signed_volume(verts, tris) <= 0.0:
            raise SystemExit(f"{name}: faces point inwards")
    tris = [t for piece in pieces for t in piece]
    what = "closed" if len(pieces) == 1 else f"{len(pieces)} closed pieces sharing edges"
    with open(path, "w", newline="\n") as f:
        f.write(f"# drape collider '{name}': generated by scripts/gen_colliders.py, do not edit\n")
        f.write(f"# {len(verts)} vertices, {len(tris)} triangles, {what}, counter-clockwise from outside\n")
        for x, y, z in verts:
            f.write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
        for a, b, c in tris:
            f.write(f"f {a} {b} {c}\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "assets", "colliders"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    table_v, table_t = table()
    torus_v, torus_t = torus()
    rocks_v, rocks_p = rocks()
    for name, verts, pieces in (("table", table_v, [table_t]), ("torus", torus_v, [torus_t]),
                                ("rocks", rocks_v, rocks_p)):
        path = os.path.join(args.out, name + ".obj")
        write_obj(path, name, verts, pieces)
        print(f"{path}: {len(verts)} vertices, {sum(len(p) for p in pieces)} triangles")
    return 0


if __name__ == "__main__":
    sys.exit(main())
