#!/usr/bin/env python3
"""scripts/paper-validation.py on two run folders whose figures are known by construction,
and one that holds an unfinished run."""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

script = Path(sys.argv[1])


def write_run(folder, complete=True, lodged=0.0, lift_fz=19.62):
    """A 6 s dig at 100 Hz: push to 3 s (fx rising 60 N/s, fz dipping to -30 N at 1 s), rotate
    and lift to 4 s, hold after with a 2 kg payload (fz 19.62 N)."""
    folder.mkdir()
    (folder / "run-request.txt").write_text("scene.yaml\n")
    rows = ["time_s,fx_N,fz_N,fy_N,payload_kg,phase"]
    for i in range(-50, 601):
        t = i / 100.0
        phase = 0 if t < 3.0 else 1 if t < 4.0 else 2
        fx = 60.0 * t if 0 <= t < 3.0 else 180.0 * (4.0 - t) if t < 4.0 else lodged if t >= 0 else 0.0
        fz = (-30.0 * t if t < 1.0 else -30.0 + 15.0 * (t - 1.0)) if 0 <= t < 3.0 else lift_fz if t < 4.0 else 19.62 if t >= 3.0 else 0.0
        rows.append(f"{t},{fx},{fz},0,{2.0 if t >= 3.0 else 0.0},{phase}")
    (folder / "forces.csv").write_text("\n".join(rows) + "\n")
    run = {"complete": complete, "particles": 123, "wall_time_s": 42.0, "dig_wall_time_s": 40.0,
           "operator_switches": [{"time_s": 3.0, "to": "rotate_lift"}, {"time_s": 4.0, "to": "hold"}]}
    (folder / "run.json").write_text(json.dumps(run))


with tempfile.TemporaryDirectory() as tmp:
    campaign = Path(tmp)
    write_run(campaign / "series-1")
    write_run(campaign / "series-2", lodged=30.0)  # a force that stays after separation
    write_run(campaign / "series-3", complete=False)
    write_run(campaign / "series-4", lift_fz=-40.0)  # pressed up harder while it curls and lifts
    out = subprocess.run([sys.executable, str(script), str(campaign)], capture_output=True, text=True, check=True).stdout
    print(out)
    row = next(line for line in out.splitlines() if line.startswith("| series-1 |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[1] == "123", cells
    assert cells[2] == "180.0 at 3.00", cells  # the lift starts at 180 N
    assert cells[3] == "89.7", cells           # the mean of 60 t over 0 to 2.99 s
    assert cells[4] == "-30.0 at 1.00", cells
    assert cells[5] == "19.6" and cells[6] == "19.6" and cells[7] == "2.00" and cells[8] == "4.00", cells
    assert cells[9] == "40", cells             # the dig's wall over every process, not the last one's
    assert "series-1: the horizontal force falls to zero when the bucket separates: agree" in out
    assert "series-2: the horizontal force falls to zero when the bucket separates: disagree" in out
    assert "series-1: the final vertical force equals the weight of the gravel inside: agree" in out
    assert "series-1: the series starts with a negative vertical force: agree" in out
    # the push's mean over its 300 samples (t = 0 to 2.99 s): -1485 N over the first 100, -3015 N over the rest
    assert ("series-1: the vertical force is more negative while the bucket moves horizontally than once it "
            "moves up") in out and "horizontal): agree (mean -15.0 N in the push, 19.6 N in the curl and lift)" in out
    assert "horizontal): disagree (mean -15.0 N in the push, -40.0 N in the curl and lift)" in out
    assert "Not complete (run or resume them): series-3" in out
print("paper-validation: ok")
