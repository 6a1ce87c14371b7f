#!/usr/bin/env python3
"""scripts/grain-size-trend.py on run folders whose figures are known by construction: one
whose push outlasts the window (its lowest vertical force after 4 s must not count), one
still running on the half domain, and one whose pile is still forming (no run.json yet)."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

script = Path(sys.argv[1])


def write_run(folder, half, end_s, complete):
    """A dig at 100 Hz from -0.5 s: the push to 5 s, fz dipping to -30 N at 1 s, back to -10 N,
    then down to -50 N at 4.5 s (past the window)."""
    folder.mkdir()
    rows = ["time_s,fx_N,fz_N,fy_N,payload_kg,phase"]
    for i in range(-50, int(round(end_s * 100)) + 1):
        t = i / 100.0
        fz = 0.0 if t < 0 else -30.0 * t if t < 1.0 else -30.0 + 20.0 * min(t - 1.0, 1.0) if t < 4.0 else -50.0 if abs(t - 4.5) < 0.005 else -10.0
        rows.append(f"{t},{10.0 * max(t, 0.0)},{fz},0,0,{0 if t < 5.0 else 1}")
    (folder / "forces.csv").write_text("\n".join(rows) + "\n")
    run = {"complete": complete, "particles": 456, "half_domain": half, "dt_s": 7e-5, "wall_s_per_simulated_s": 321.0,
           "operator_switches": [{"time_s": 5.0, "from": "push", "to": "rotate_lift"}] if end_s > 5.0 else []}
    (folder / "run.json").write_text(json.dumps(run))
    (folder / "pile.json").write_text(json.dumps({"bulk_unit_weight_kN_m3": 14.123}))


with tempfile.TemporaryDirectory() as tmp:
    write_run(Path(tmp) / "d14", half=False, end_s=6.0, complete=True)
    write_run(Path(tmp) / "d11", half=True, end_s=2.5, complete=False)
    (Path(tmp) / "d09").mkdir()  # its pile still forming
    done = subprocess.run([sys.executable, str(script), f"14={tmp}/d14", f"11={tmp}/d11", f"9={tmp}/d09"],
                          capture_output=True, text=True, check=True)
    out = done.stdout
    print(out)
    cells = {}
    for line in out.splitlines():
        if line.startswith(("| 14 mm", "| 11 mm", "| 9 mm")):
            row = [c.strip() for c in line.strip("|").split("|")]
            cells[row[0]] = row
    d14, d11, d09 = cells["14 mm"], cells["11 mm"], cells["9 mm"]
    assert d14[1] == "full" and d14[2] == "456" and d14[3] == "14.12 kN/m³ (14.3)", d14
    assert d14[4] == "7e-05 s", d14
    assert d14[5] == "-30.0 N (−100 N)" and d14[6] == "1.00 s", d14  # the -50 N at 4.5 s is past the window
    assert d14[7] == "5.00 s" and d14[8] == "6.00 s" and d14[9] == "321", d14
    assert d11[1] == "half" and d11[5] == "-30.0 N (−50 N)" and d11[7] == "" and d11[8] == "2.50 s (not complete)", d11
    assert d09[2] == "" and d09[3] == "(14.7)" and d09[5] == "(−35 N)" and d09[8] == "no dig yet", d09
    assert "d09: no run.json" in done.stderr, done.stderr
    bad = subprocess.run([sys.executable, str(script), f"{tmp}/d14"], capture_output=True, text=True)
    assert bad.returncode == 2 and "not D50_MM=RUN_DIR" in bad.stderr, bad
print("grain-size-trend: ok")
