#!/usr/bin/env python3
"""scripts/earth_pressure.py against closed forms (Rankine for a smooth blade, Coulomb for the
planar wedge, the log spiral between Rankine and the wedge) and scripts/blade-forces.py on
blade run folders whose forces are known by construction: H = 2 gamma d^2 over the window,
V = 0.5 H, so the table must give the exponent 2 and V/H 0.50."""
import json
import math
import subprocess
import sys
import tempfile
from pathlib import Path

script = Path(sys.argv[1])
sys.path.insert(0, str(script.parent))
import earth_pressure as ep  # noqa: E402

# a smooth blade: both solutions are Rankine's passive wedge
for phi in (25.0, 35.0, 45.0):
    assert abs(ep.wedge_n_gamma(phi, 0.0) - ep.rankine_kp(phi) / 2) < 1e-3 * ep.rankine_kp(phi), phi
    assert abs(ep.log_spiral_n_gamma(phi, 0.0) - ep.rankine_kp(phi) / 2) < 5e-3 * ep.rankine_kp(phi), phi
# a rough blade: the wedge is Coulomb's; the spiral lies below it and above Rankine
for phi, delta in ((30.0, 15.0), (35.0, 25.0), (35.0, 35.0), (40.0, 30.0)):
    wedge, spiral = ep.wedge_n_gamma(phi, delta), ep.log_spiral_n_gamma(phi, delta)
    assert abs(wedge - ep.coulomb_kp(phi, delta) / 2) < 1e-3 * wedge, (phi, delta, wedge)
    assert ep.rankine_kp(phi) / 2 < spiral < wedge, (phi, delta, spiral, wedge)
# the log spiral against Caquot and Kerisel's table (phi = delta = 30 deg: Kp about 6.4-6.7)
assert 6.2 < 2 * ep.log_spiral_n_gamma(30.0, 30.0) < 6.9, ep.log_spiral_n_gamma(30.0, 30.0)

GAMMA_N_M3 = 15000.0


def write_run(folder, depth_m):
    folder.mkdir()
    h_n = 2.0 * GAMMA_N_M3 * depth_m ** 2
    rows = ["time_s,fx_N,fz_N,fy_N,x_m,z_m,pitch_deg,phase"]
    for i in range(401):
        x = -0.0005 + 0.0005 * i
        ramp = min(1.0, (x + 0.0005) / 0.05)  # builds up over the first 5 cm
        rows.append(f"{i / 100},{h_n * ramp},{-0.5 * h_n * ramp},0,{x},{0.16 - depth_m},0,3")
    (folder / "forces.csv").write_text("\n".join(rows) + "\n")
    run = {"wall_time_s": 600.0, "pile": {"height_m": 0.16, "bulk_unit_weight_kN_m3": GAMMA_N_M3 / 1000}}
    (folder / "run.json").write_text(json.dumps(run))


with tempfile.TemporaryDirectory() as tmp:
    root = Path(tmp)
    runs = []
    for d in (0.06, 0.09, 0.12):
        write_run(root / f"d{d}", d)
        runs.append(str(root / f"d{d}"))
    for name, kind, angle in (("box", "box", 35.0), ("plate", "plate", 25.0)):
        (root / f"{name}.json").write_text(json.dumps({"kind": kind, "residual_angle_deg": angle}))
    out = subprocess.run([sys.executable, str(script), *runs, "--phi", str(root / "box.json"),
                          "--delta", str(root / "plate.json"), "--window", "0.10", "0.20"],
                         capture_output=True, text=True, check=True).stdout
    print(out)
    assert "n = 2.00" in out, out
    table = [line for line in out.splitlines() if line.startswith("| 0.")]
    assert len(table) == 3, out
    for line, d in zip(table, (0.06, 0.09, 0.12)):
        cells = [c.strip() for c in line.strip("|").split("|")]
        assert abs(float(cells[1]) - 2.0 * GAMMA_N_M3 * d * d / 0.10) <= 1.0, cells  # per metre of the slice
        assert cells[4] == "0.50", cells
        predicted = GAMMA_N_M3 * d * d * ep.log_spiral_n_gamma(35.0, 25.0) * math.cos(math.radians(25.0))
        assert abs(float(cells[7]) - predicted) <= 1.0, (cells, predicted)
print("blade forces: ok")
