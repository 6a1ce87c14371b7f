#!/usr/bin/env python3
"""The blade check of docs/validation.md, section 6: the steady forces of the blade runs
(scenes/blade/d*.yaml) against the fundamental earthmoving equation (Reece 1964; McKyes 1985),
with phi and delta measured on the simulated material by `bucketdem shear` (scenes/shear/).

Per run folder (forces.csv, run.json): the cutting depth d (bed height H minus the blade
tip's z), the steady horizontal force H and vertical force V (upward on the blade), the means
over the blade's displacement window --window (m); per metre of the slice's width and scaled
to a 0.30 m blade. The prediction: P = gamma d^2 N_gamma w, H = P cos(delta), V = P sin(delta),
delta at most phi (a blade rougher than the soil shears the soil beside it),
gamma the bed's bulk unit weight (run.json's pile), N_gamma of the log-spiral failure
(Hettiaratchi and Reece) and of McKyes's planar wedge (scripts/earth_pressure.py). Then the
depth-squared check (the exponent n of H = k d^n, and H / d^2 against its mean) and V / H
against tan(delta). Markdown on stdout."""
import argparse
import csv
import json
import math
import pathlib
import statistics
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import earth_pressure  # noqa: E402


def steady_forces(run_dir, window_m):
    """(d_m, H_N, V_N, H_sd_N, gamma_N_m3, wall_s) of a blade run: the means over the window of
    the blade's displacement from its first row."""
    run = json.loads((run_dir / "run.json").read_text())
    rows = list(csv.DictReader(line for line in (run_dir / "forces.csv").open() if not line.startswith("#")))
    x0 = float(rows[0]["x_m"])
    h, v = [], []
    for r in rows:
        travel = float(r["x_m"]) - x0
        if window_m[0] <= travel <= window_m[1]:
            h.append(float(r["fx_N"]))
            v.append(-float(r["fz_N"]))  # fz_N is positive downward; the soil pushes the blade up
    if len(h) < 2:
        raise SystemExit(f"{run_dir}: fewer than two rows within the window {window_m} m")
    pile = run["pile"]
    depth_m = pile["height_m"] - float(rows[0]["z_m"])
    return (depth_m, statistics.fmean(h), statistics.fmean(v), statistics.stdev(h),
            pile["bulk_unit_weight_kN_m3"] * 1000.0, run.get("wall_time_s", float("nan")))


def shear_angle(files, key):
    """mean and standard deviation of an angle over shear.json files"""
    angles = [json.loads(pathlib.Path(f).read_text())[key] for f in files]
    return statistics.fmean(angles), (statistics.stdev(angles) if len(angles) > 1 else float("nan")), angles


def power_fit(depths, forces):
    """n and k of forces = k depths^n (least squares in logs)"""
    lx = [math.log(d) for d in depths]
    ly = [math.log(f) for f in forces]
    mx, my = statistics.fmean(lx), statistics.fmean(ly)
    n = sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
    return n, math.exp(my - n * mx)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", type=pathlib.Path, help="blade run folders")
    parser.add_argument("--phi", nargs="+", required=True, help="shear.json files of kind box (phi)")
    parser.add_argument("--delta", nargs="+", required=True, help="shear.json files of kind plate (delta)")
    parser.add_argument("--angle", choices=["residual_angle_deg", "peak_angle_deg"], default="residual_angle_deg",
                        help="which angle of the shear tests the prediction takes")
    parser.add_argument("--window", nargs=2, type=float, default=[0.02, 0.05], metavar=("FROM_M", "TO_M"),
                        help="the blade's displacement window of the steady forces (default: after the load has "
                        "built up, before the spoil heaps in front of the blade; docs/validation.md, section 6)")
    parser.add_argument("--slice-width", type=float, default=0.10, help="the slice's width (m)")
    parser.add_argument("--blade-width", type=float, default=0.30, help="the blade the forces are scaled to (m)")
    args = parser.parse_args()
    phi, phi_sd, phis = shear_angle(args.phi, args.angle)
    measured_delta, delta_sd, deltas = shear_angle(args.delta, args.angle)
    # the blade cannot hold the soil by more than the soil holds itself: above phi a layer of
    # grains moves with the blade and the interface is soil on soil
    delta = min(measured_delta, phi)
    ng_spiral = earth_pressure.log_spiral_n_gamma(phi, delta)
    ng_wedge = earth_pressure.wedge_n_gamma(phi, delta)
    print(f"phi = {phi:.1f} ± {phi_sd:.1f} deg ({', '.join(f'{a:.1f}' for a in phis)}), "
          f"delta = {measured_delta:.1f} ± {delta_sd:.1f} deg ({', '.join(f'{a:.1f}' for a in deltas)}), "
          f"{args.angle}; the prediction's delta {delta:.1f} deg (at most phi); N_gamma {ng_spiral:.2f} (log spiral), {ng_wedge:.2f} (planar wedge); "
          f"window {args.window[0]:g}-{args.window[1]:g} m of the blade's travel\n")
    print("| d (m) | H (N/m) | ± sd | V (N/m) | V/H | H, 0.30 m blade (N) | V, 0.30 m blade (N) "
          "| predicted H, log spiral (N/m) | H / predicted | predicted H, wedge (N/m) | wall (min) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    rows = sorted(steady_forces(r, args.window) for r in args.runs)
    for d, h, v, sd, gamma, wall_s in rows:
        hm, vm, sdm = h / args.slice_width, v / args.slice_width, sd / args.slice_width
        spiral = gamma * d * d * ng_spiral * math.cos(math.radians(delta))
        wedge = gamma * d * d * ng_wedge * math.cos(math.radians(delta))
        print(f"| {d:.3f} | {hm:.0f} | {sdm:.0f} | {vm:.0f} | {v / h:.2f} | {hm * args.blade_width:.1f} "
              f"| {vm * args.blade_width:.1f} | {spiral:.0f} | {hm / spiral:.2f} | {wedge:.0f} | {wall_s / 60:.0f} |")
    print(f"\ntan(delta) = {math.tan(math.radians(delta)):.2f}; bed unit weight "
          f"{', '.join(f'{r[4] / 1000:.2f}' for r in rows)} kN/m³")
    if len(rows) >= 2:
        n, _ = power_fit([r[0] for r in rows], [r[1] for r in rows])
        k = [r[1] / r[0] ** 2 for r in rows]
        km = statistics.fmean(k)
        spread = ", ".join(f"{(x / km - 1) * 100:+.0f} %" for x in k)
        print(f"H = k d^n: n = {n:.2f}; H / d² against its mean: {spread}")


if __name__ == "__main__":
    main()
