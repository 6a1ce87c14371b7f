#!/usr/bin/env python3
"""The validation table of the paper's series (docs/validation.md) from their run folders.

    scripts/paper-validation.py CAMPAIGN_DIR [--out TABLE.md]

CAMPAIGN_DIR holds one `bucketdem run` folder per series (series-1/, ..., as `bucketdem
campaign scenes/series/*.yaml --out CAMPAIGN_DIR` makes them), each with forces.csv and
run.json. Per series: peak horizontal force; mean horizontal force during penetration (the
operator's push phase after first contact); the most negative vertical force during
penetration and when; the final vertical force (mean of the last second) against the
payload's weight; the payload's mass; the time of separation (the operator's switch to
hold); the dig's wall time (summed over resumes). Then the paper's statements that a run alone can check, each marked agree
or disagree with its number. Folders without a complete run are listed as missing.
"""
import argparse
import csv
import json
import math
import sys
from pathlib import Path

G_M_S2 = 9.81
PUSH_PHASE, LIFT_PHASE = 0, 1  # forces.csv `phase`: 0 push, 1 rotate and lift, 2 hold
FINAL_WINDOW_S = 1.0
# a force "falls to zero": below this share of its peak half a second after separation
ZERO_SHARE = 0.05
# the final vertical force "equals" the payload's weight within this share
WEIGHT_SHARE = 0.10


def read_rows(forces_csv):
    with open(forces_csv, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def separation_time_s(run):
    for switch in run.get("operator_switches", []):
        if switch.get("to") == "hold":
            return switch["time_s"]
    return None


def series_figures(run_dir):
    """The table's figures of one run folder, or None when its run is not complete."""
    run_json = run_dir / "run.json"
    if not run_json.exists() or not (run_dir / "forces.csv").exists():
        return None
    run = json.loads(run_json.read_text())
    if not run.get("complete"):
        return None
    rows = read_rows(run_dir / "forces.csv")
    dig = [r for r in rows if r["time_s"] >= 0.0]
    push = [r for r in dig if int(r["phase"]) == PUSH_PHASE]
    end_s = dig[-1]["time_s"]
    final = [r for r in dig if r["time_s"] >= end_s - FINAL_WINDOW_S]
    peak = max(dig, key=lambda r: r["fx_N"])
    lowest = min(push, key=lambda r: r["fz_N"]) if push else None
    lift = [r for r in dig if int(r["phase"]) == LIFT_PHASE]
    separation = separation_time_s(run)
    after = [r for r in dig if separation is not None and r["time_s"] >= separation + 0.5]
    payload_kg = final[-1]["payload_kg"]
    return {
        "name": run_dir.name,
        "peak_fx_N": peak["fx_N"],
        "peak_fx_time_s": peak["time_s"],
        "push_mean_fx_N": sum(r["fx_N"] for r in push) / len(push) if push else math.nan,
        "push_min_fz_N": lowest["fz_N"] if lowest else math.nan,
        "push_min_fz_time_s": lowest["time_s"] if lowest else math.nan,
        "first_fz_N": min((r["fz_N"] for r in push if r["time_s"] <= 2.0), default=math.nan),
        "push_mean_fz_N": sum(r["fz_N"] for r in push) / len(push) if push else math.nan,
        "lift_mean_fz_N": sum(r["fz_N"] for r in lift) / len(lift) if lift else math.nan,
        "final_fz_N": sum(r["fz_N"] for r in final) / len(final),
        "payload_kg": payload_kg,
        "payload_weight_N": payload_kg * G_M_S2,
        "separation_s": separation,
        "fx_after_separation_N": max((abs(r["fx_N"]) for r in after), default=math.nan),
        # the dig's wall time summed over every process that made it (a resumed run's
        # wall_time_s is its last process's only)
        "wall_s": run.get("dig_wall_time_s", math.nan),
        "particles": run.get("particles"),
    }


def number(v, digits=1):
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def statements(figures):
    """The paper's statements a run alone can check, one line each: agree or disagree, and why."""
    lines = []
    for f in figures:
        falls = f["fx_after_separation_N"] <= ZERO_SHARE * f["peak_fx_N"]
        lines.append(f"- {f['name']}: the horizontal force falls to zero when the bucket separates: "
                     f"{'agree' if falls else 'disagree'} (peak {number(f['peak_fx_N'])} N, at most "
                     f"{number(f['fx_after_separation_N'])} N from 0.5 s after separation)")
        weight = f["payload_weight_N"]
        equal = weight > 0 and abs(f["final_fz_N"] - weight) <= WEIGHT_SHARE * weight
        lines.append(f"- {f['name']}: the final vertical force equals the weight of the gravel inside: "
                     f"{'agree' if equal else 'disagree'} ({number(f['final_fz_N'])} N against "
                     f"{number(weight)} N)")
        negative = f["first_fz_N"] < 0.0
        lines.append(f"- {f['name']}: the series starts with a negative vertical force: "
                     f"{'agree' if negative else 'disagree'} (lowest {number(f['first_fz_N'])} N in the "
                     f"first 2 s of penetration)")
    for f in figures:
        deeper = f["push_mean_fz_N"] < f["lift_mean_fz_N"]
        lines.append(f"- {f['name']}: the vertical force is more negative while the bucket moves horizontally than "
                     f"once it moves up (the simulation's side of the paper's discrepancy, worst where the "
                     f"trajectory stays horizontal): {'agree' if deeper else 'disagree'} (mean "
                     f"{number(f['push_mean_fz_N'])} N in the push, {number(f['lift_mean_fz_N'])} N in the curl "
                     f"and lift)")
    lines.append("- the discrepancy is worst where the trajectory stays horizontal or dips, and jumps come "
                 "from a grain lodged between bucket and pile: not checked here (they compare with the "
                 "measured records, which `bucketdem compare` reads)")
    return lines


def table(campaign_dir):
    dirs = sorted((d for d in campaign_dir.iterdir() if d.is_dir() and (d / "run-request.txt").exists()),
                  key=lambda d: d.name)
    figures, missing = [], []
    for d in dirs:
        f = series_figures(d)
        (figures if f else missing).append(f or d.name)
    out = ["| series | grains | peak fx (N) at (s) | mean fx in penetration (N) | lowest fz in penetration "
           "(N) at (s) | final fz (N) | payload weight (N) | payload (kg) | separation (s) | dig wall (s) |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for f in figures:
        out.append(f"| {f['name']} | {f['particles']} | {number(f['peak_fx_N'])} at {number(f['peak_fx_time_s'], 2)} | "
                   f"{number(f['push_mean_fx_N'])} | {number(f['push_min_fz_N'])} at "
                   f"{number(f['push_min_fz_time_s'], 2)} | {number(f['final_fz_N'])} | "
                   f"{number(f['payload_weight_N'])} | {number(f['payload_kg'], 2)} | "
                   f"{number(f['separation_s'], 2)} | {number(f['wall_s'], 0)} |")
    out.append("")
    out.extend(statements(figures))
    if missing:
        out.append("")
        out.append("Not complete (run or resume them): " + ", ".join(missing))
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("campaign_dir", type=Path)
    parser.add_argument("--out", type=Path, help="write the table here (default: stdout)")
    args = parser.parse_args()
    if not args.campaign_dir.is_dir():
        print(f"paper-validation: {args.campaign_dir}: no such folder", file=sys.stderr)
        return 2
    text = table(args.campaign_dir)
    if args.out:
        args.out.write_text(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
