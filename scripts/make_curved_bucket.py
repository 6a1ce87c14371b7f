#!/usr/bin/env python3
"""Writes assets/bucket_curved_teeth.obj: the `bucket_geometry` alternative of the
effect catalogue (docs/analysis.md) -- the paper's bucket with the curvature and the
teeth it ignored: a floor, a back curved as a half circle of radius 0.07 m in six flat
segments, a short top lip, two side plates (each in two halves) and four teeth. Every part is a convex prism
(a convex polygon in the x-z plane extruded across y), 6 mm thick; same frame as
assets/bucket.obj (docs/bucket.md): origin at the cutting edge, x forward, z up, metres.

Run from the repository root: python3 scripts/make_curved_bucket.py
"""
import math

T = 0.006            # plate thickness, m
HALF_IN = 0.149      # inner half width (0.298 m between the side plates, as bucket.obj)
R = 0.07             # back curvature radius, m
CX, CZ = -0.09, 0.07 # centre of the half circle (the floor ends at x = -0.09)
SEGMENTS = 6


def prism(polygon_xz, y0, y1):
    """vertices and faces of a convex polygon (x, z) extruded from y0 to y1"""
    n = len(polygon_xz)
    verts = [(x, y0, z) for x, z in polygon_xz] + [(x, y1, z) for x, z in polygon_xz]
    faces = [list(range(n)), list(range(n, 2 * n))]
    faces += [[k, (k + 1) % n, n + (k + 1) % n, n + k] for k in range(n)]
    return verts, faces


def outward(verts, faces):
    """orders every face counter-clockwise seen from outside"""
    c = [sum(v[i] for v in verts) / len(verts) for i in range(3)]
    out = []
    for f in faces:
        a, b, d = verts[f[0]], verts[f[1]], verts[f[2]]
        u = [b[i] - a[i] for i in range(3)]
        w = [d[i] - a[i] for i in range(3)]
        nrm = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        fc = [sum(verts[k][i] for k in f) / len(f) for i in range(3)]
        out.append(f if sum(nrm[i] * (fc[i] - c[i]) for i in range(3)) > 0 else f[::-1])
    return out


def slab_between(p0, p1):
    """a plate whose inner face runs from p0 to p1 (x, z), thickness T away from the centre"""
    dx, dz = p1[0] - p0[0], p1[1] - p0[1]
    length = math.hypot(dx, dz)
    nx, nz = dz / length, -dx / length          # one normal of the segment
    mx, mz = (p0[0] + p1[0]) / 2 - CX, (p0[1] + p1[1]) / 2 - CZ
    if nx * mx + nz * mz < 0:                   # point it away from the circle's centre
        nx, nz = -nx, -nz
    return [p0, p1, (p1[0] + T * nx, p1[1] + T * nz), (p0[0] + T * nx, p0[1] + T * nz)]


def main():
    parts = []
    # floor: inner face z = 0 from the cutting edge back to where the curve starts
    parts.append(("bottom", [(0.0, 0.0), (CX, 0.0), (CX, -T), (0.0, -T)], -HALF_IN, HALF_IN))
    # the curved back: inner points on the half circle from the floor (-90 deg) round the
    # back (180 deg) to the top (90 deg)
    arc = [(CX + R * math.cos(math.radians(-90 - 180 * k / SEGMENTS)),
            CZ + R * math.sin(math.radians(-90 - 180 * k / SEGMENTS))) for k in range(SEGMENTS + 1)]
    for k in range(SEGMENTS):
        parts.append((f"back_{k + 1}", slab_between(arc[k], arc[k + 1]), -HALF_IN, HALF_IN))
    # top lip: from the end of the curve 0.04 m forward, under face at z = 0.14
    top = CZ + R
    parts.append(("top", [(CX, top), (CX + 0.04, top), (CX + 0.04, top + T), (CX, top + T)], -HALF_IN, HALF_IN))
    # side plates: the hull of the inner profile grown by the thickness, 0.10 m high at the front
    side = [(0.0, -T), (0.0, 0.10), (CX + 0.04, top + T), (CX, top + T)]
    side += [(CX + (R + T) * math.cos(math.radians(a)), CZ + (R + T) * math.sin(math.radians(a)))
             for a in range(100, 271, 10)]
    # counter-clockwise order by angle about the profile's centre keeps the polygon convex
    cx = sum(p[0] for p in side) / len(side)
    cz = sum(p[1] for p in side) / len(side)
    side.sort(key=lambda p: math.atan2(p[1] - cz, p[0] - cx))
    # the 22-point profile would make a 44-vertex part, and the contact kernels take at most 32
    # (dem::kMaxShapeVertices): each side is two convex halves either side of a chord
    half = len(side) // 2
    pieces = {"lower": side[:half + 1], "upper": side[half:] + side[:1]}
    for y0, y1, which in ((HALF_IN, HALF_IN + T, "left"), (-HALF_IN - T, -HALF_IN, "right")):
        for piece, polygon in pieces.items():
            parts.append((f"side_{which}_{piece}", polygon, y0, y1))
    # four teeth: wedges 0.03 m ahead of the cutting edge, 0.02 m wide, on the floor's line
    for k, y in enumerate((-0.111, -0.037, 0.037, 0.111)):
        wedge = [(-0.02, 0.0), (-0.02, -T), (0.03, -0.004), (0.03, -0.002)]
        parts.append((f"tooth_{k + 1}", wedge, y - 0.01, y + 0.01))

    lines = ["# bucketdem: the curved bucket with teeth (scripts/make_curved_bucket.py writes this file).",
             "# Bucket frame as assets/bucket.obj (docs/bucket.md); metres; one convex object per part."]
    base = 1
    for name, poly, y0, y1 in parts:
        verts, faces = prism(poly, y0, y1)
        faces = outward(verts, faces)
        lines.append(f"o {name}")
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in verts]
        lines += ["f " + " ".join(str(base + i) for i in f) for f in faces]
        base += len(verts)
    with open("assets/bucket_curved_teeth.obj", "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
