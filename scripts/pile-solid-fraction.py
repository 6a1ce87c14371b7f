#!/usr/bin/env python3
"""Solid fraction of a pile in slabs along x and layers along z, from a dig snapshot.

Reads the grains of a ParaView snapshot (`RUN/snapshots/dig-0000.vtp`: each grain's faces, tagged
with its id), takes each grain's volume and centroid from its faces, and prints the solid fraction
(solid volume of the grains whose centroids lie in a box / the box's volume) of:
  - the region from --from-x to the back plate less two sizes, two sizes off the floor, the side
    plates and H (the region of the pile's figures, docs/scene-format.md);
  - slabs --slab-m long across that region, along x;
  - layers --layer-m thick behind --crest-x (the body under the flat top), along z.
Used for docs/validation.md, section 2 (where the H = 0.31 m pile is dense and where it is not).

Usage: scripts/pile-solid-fraction.py SNAPSHOT.vtp --height-m 0.31 --from-x-m 0.07 --crest-x-m 0.28
"""
import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import vtk_polydata  # noqa: E402


def grains(path):
    """Volume (m^3) and centroid (m) of every grain, from its faces (divergence theorem)."""
    p = vtk_polydata.piece(path)
    vertices = vtk_polydata.points(p)
    polys = p.find("Polys")
    conn = vtk_polydata.array(polys, "connectivity").astype(np.int64)
    ends = vtk_polydata.array(polys, "offsets").astype(np.int64)
    ids = vtk_polydata.array(p.find("CellData"), "id").astype(np.int64)
    volume = np.zeros(ids.max() + 1)
    moment = np.zeros((ids.max() + 1, 3))
    start = 0
    for face, end in enumerate(ends):
        corners = vertices[conn[start:end]]
        start = end
        for b, c in zip(corners[1:-1], corners[2:]):  # a fan of triangles from the first corner
            v = np.dot(corners[0], np.cross(b, c)) / 6.0  # the tetrahedron with the origin
            volume[ids[face]] += v
            moment[ids[face]] += v * (corners[0] + b + c) / 4.0
    return volume, moment / volume[:, None]


def solid_fraction(volume, centroid, lo, hi):
    inside = np.all((centroid >= lo) & (centroid < hi), axis=1)
    return volume[inside].sum() / np.prod(np.subtract(hi, lo)), int(inside.sum())


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("snapshot", help="a run's snapshots/dig-0000.vtp (the pile when the dig starts)")
    p.add_argument("--height-m", type=float, required=True, help="H (m)")
    p.add_argument("--from-x-m", type=float, required=True, help="where the region starts along x (m)")
    p.add_argument("--crest-x-m", type=float, required=True, help="where the layers start along x (m)")
    p.add_argument("--back-x-m", type=float, default=0.40, help="the box's back plate (m, default 0.40)")
    p.add_argument("--half-width-m", type=float, default=0.30, help="half the bin's width (m, default 0.30)")
    p.add_argument("--clear-m", type=float, default=0.04, help="two largest sizes (m, default 0.04)")
    p.add_argument("--slab-m", type=float, default=0.03, help="slab length along x (m, default 0.03)")
    p.add_argument("--layer-m", type=float, default=0.04, help="layer thickness along z (m, default 0.04)")
    a = p.parse_args()
    volume, centroid = grains(a.snapshot)
    print(f"{len(volume)} grains, {volume.sum():.5f} m^3 of solid")
    y, x1, z0, z1 = a.half_width_m - a.clear_m, a.back_x_m - a.clear_m, a.clear_m, a.height_m - a.clear_m
    sf, n = solid_fraction(volume, centroid, [a.from_x_m, -y, z0], [x1, y, z1])
    print(f"region x {a.from_x_m:.3f}-{x1:.3f} m, z {z0:.3f}-{z1:.3f} m: solid fraction {sf:.4f} ({n} grains)")
    for x in np.arange(a.from_x_m, x1 - 0.5 * a.slab_m, a.slab_m):
        sf, n = solid_fraction(volume, centroid, [x, -y, z0], [min(x + a.slab_m, x1), y, z1])
        print(f"  slab x {x:.3f}-{min(x + a.slab_m, x1):.3f} m: {sf:.3f} ({n} grains)")
    for z in np.arange(z0, z1 - 0.5 * a.layer_m, a.layer_m):
        sf, n = solid_fraction(volume, centroid, [a.crest_x_m, -y, z], [x1, y, min(z + a.layer_m, z1)])
        print(f"  layer z {z:.3f}-{min(z + a.layer_m, z1):.3f} m behind x = {a.crest_x_m:.3f} m: {sf:.3f} ({n} grains)")


if __name__ == "__main__":
    main()
