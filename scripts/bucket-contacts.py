#!/usr/bin/env python3
"""Where the grains press on the bucket, from a run's contact snapshot.

    scripts/bucket-contacts.py RUN/snapshots/contacts-NNNN.vtp --edge-z-m H [--bin-end-x-m 0.39]

Reads the contact network (docs/run-output.md: one polyline per contact, a grain-bucket or
grain-plate contact ending at its contact point, `particle_b` -1), keeps the contacts on a
bucket or bin part that lie off the floor and the side plates and in front of the back plate
(--bin-end-x-m), and prints the strongest, then the count and the summed force on the bucket
of all of them and of those within 6 mm under the cutting edge's height H (the front face of
the bucket's 6 mm floor plate, docs/bucket.md). Used for docs/validation.md, section 3.
"""
import argparse
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import vtk_polydata  # noqa: E402

FLOOR_PLATE_M = 0.006  # the floor plate's thickness under the cutting edge (docs/bucket.md)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("contacts", help="a run's snapshots/contacts-NNNN.vtp")
    p.add_argument("--edge-z-m", type=float, required=True, help="the cutting edge's height at that time (m)")
    p.add_argument("--bin-end-x-m", type=float, default=0.39, help="contacts beyond this x are the back plate's (m)")
    p.add_argument("--show", type=int, default=10, help="how many of the strongest to list")
    a = p.parse_args()
    p = vtk_polydata.piece(a.contacts)
    points = vtk_polydata.points(p)
    lines, cells = p.find("Lines"), p.find("CellData")
    conn = vtk_polydata.array(lines, "connectivity").astype(int)
    ends = vtk_polydata.array(lines, "offsets").astype(int)
    other, normal = vtk_polydata.array(cells, "particle_b"), vtk_polydata.array(cells, "normal_force_N")
    force = vtk_polydata.array(cells, "force_N", 3)
    at = points[conn[ends - 1]]  # a contact with a part ends at its contact point
    part = (other < 0) & (at[:, 2] > 0.001) & (np.abs(at[:, 1]) < 0.29) & (at[:, 0] < a.bin_end_x_m)
    for i in sorted(np.flatnonzero(part), key=lambda i: -normal[i])[: a.show]:
        print(f"{normal[i]:6.1f} N at x {at[i, 0]:.3f} y {at[i, 1]:.3f} z {at[i, 2]:.3f} m, on the bucket "
              f"{np.round(force[i], 1)} N")
    edge = part & (at[:, 2] <= a.edge_z_m) & (at[:, 2] >= a.edge_z_m - FLOOR_PLATE_M)
    for label, keep in (("every contact on the bucket", part), ("on the floor plate's front face", edge)):
        total = force[keep].sum(axis=0)  # force_N is on B, the part
        print(f"{label}: {int(keep.sum())}, force on the bucket x {total[0]:.1f} y {total[1]:.1f} z {total[2]:.1f} N")


if __name__ == "__main__":
    main()
