# pvpython script: opens a run's ParaView collections (snapshots/dig.pvd, contacts.pvd,
# bucket.pvd), steps through their times and prints what it read; exits 1 if a collection
# cannot be read, has no time steps, or lacks one of the arrays docs/run-output.md lists.
# usage: pvpython scripts/paraview-check.py RUN_DIR
import os
import sys

from paraview.simple import OpenDataFile, UpdatePipeline, servermanager

EXPECTED = {
    "dig.pvd": ["id", "shape_id", "size_m", "speed_m_s", "velocity_m_s", "angular_velocity_rad_s",
                "contact_force_N"],
    "contacts.pvd": ["normal_force_N", "force_N", "particle_a", "particle_b"],
    "bucket.pvd": ["part"],
}


def check(path, arrays):
    reader = OpenDataFile(path)
    if reader is None:
        raise SystemExit(f"{path}: ParaView cannot open it")
    times = list(reader.TimestepValues) if hasattr(reader.TimestepValues, "__len__") else [reader.TimestepValues]
    if not times:
        raise SystemExit(f"{path}: no time steps")
    for t in times:
        UpdatePipeline(time=t, proxy=reader)
    data = servermanager.Fetch(reader)
    cells = data.GetCellData()
    missing = [a for a in arrays if cells.GetArray(a) is None]
    if missing:
        raise SystemExit(f"{path}: no cell data {', '.join(missing)}")
    line = (f"{os.path.basename(path)}: {len(times)} time steps ({times[0]:g} to {times[-1]:g} s); the last: "
            f"{data.GetNumberOfPoints()} points, {data.GetNumberOfCells()} cells")
    force = cells.GetArray("normal_force_N")
    if force is not None and data.GetNumberOfCells() > 0:
        low, high = force.GetRange()
        line += f", normal_force_N {low:g} to {high:g} N"
    print(line)


run_dir = sys.argv[1]
for name, arrays in EXPECTED.items():
    check(os.path.join(run_dir, "snapshots", name), arrays)
print("paraview check: ok")
