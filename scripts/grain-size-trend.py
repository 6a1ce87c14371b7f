#!/usr/bin/env python3
"""The grain-size trend of series 9 (docs/validation.md, section 5) from its run folders.

    scripts/grain-size-trend.py D50_MM=RUN_DIR [D50_MM=RUN_DIR ...] [--out TABLE.md]

Each RUN_DIR is a `bucketdem run` folder of series 9 at one grain size (complete, or stopped or
still running: its first seconds are what counts; a folder without run.json yet, its pile still
forming, gets a row that says so). Per run: the domain, the grains, the pile's
bulk unit weight, the time step, the most negative vertical force during penetration (the
operator's push after first contact) within the first WINDOW_S of the dig and when, the end
of penetration, the dig time recorded, and the wall seconds per simulated second; the paper's
numbers beside them (its initial negative vertical force: 100, 50 and 35 N at D50 14, 11 and
9 mm; bulk unit weight 14.3, 14.4 and 14.7 kN/m^3).
"""
import argparse
import csv
import json
import math
import sys
from pathlib import Path

WINDOW_S = 4.0  # s of dig: the paper's negative force peaks in the first seconds
PUSH_PHASE = 0  # forces.csv `phase`: 0 push
PAPER = {14: (100.0, 14.3), 11: (50.0, 14.4), 9: (35.0, 14.7)}  # D50 mm: (-min fz N, kN/m^3)


def figures(d50_mm, run_dir):
    run = json.loads((run_dir / "run.json").read_text())
    pile = json.loads((run_dir / "pile.json").read_text())
    with open(run_dir / "forces.csv", newline="") as f:
        rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    dig = [r for r in rows if 0.0 <= r["time_s"] <= WINDOW_S]
    push = [r for r in dig if int(r["phase"]) == PUSH_PHASE]
    lowest = min(push, key=lambda r: r["fz_N"]) if push else None
    push_end = next((s["time_s"] for s in run.get("operator_switches", []) if s.get("from") == "push"), None)
    return {
        "d50_mm": d50_mm,
        "domain": "half" if run.get("half_domain") else "full",
        "particles": run.get("particles"),
        "bulk_kN_m3": pile.get("bulk_unit_weight_kN_m3"),
        "dt_s": run.get("dt_s"),
        "min_fz_N": lowest["fz_N"] if lowest else math.nan,
        "min_fz_time_s": lowest["time_s"] if lowest else math.nan,
        "push_end_s": push_end,
        "recorded_s": rows[-1]["time_s"] if rows else math.nan,
        "wall_s_per_s": run.get("wall_s_per_simulated_s"),
        "complete": run.get("complete"),
        "started": True,
    }


def not_started(d50_mm):
    """The row of a run whose dig has not started (no run.json yet): the paper's numbers alone."""
    return {"d50_mm": d50_mm, "domain": "", "particles": "", "bulk_kN_m3": None, "dt_s": None,
            "min_fz_N": None, "min_fz_time_s": None, "push_end_s": None, "recorded_s": None,
            "wall_s_per_s": None, "complete": False, "started": False}


def number(v, digits=1):
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def quantity(v, digits, unit):
    text = number(v, digits)
    return f"{text} {unit}" if text else ""


def seconds(v):
    return quantity(v, 2, "s")


def beside(ours, paper):
    """Our figure with the paper's in brackets after it."""
    return f"{ours} ({paper})".strip()


def table(runs):
    out = ["| D50 | domain | grains | bulk unit weight (paper) | time step | most negative vertical force in "
           f"the first {WINDOW_S:g} s of penetration (paper) | at | push ends | dig recorded | wall s per simulated s |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for f in runs:
        paper_fz, paper_bulk = PAPER.get(round(f["d50_mm"]), (None, None))
        recorded = ("no dig yet" if not f["started"] else
                    seconds(f["recorded_s"]) + ("" if f["complete"] else " (not complete)"))
        step = "" if f["dt_s"] is None else f"{f['dt_s']:.3g} s"
        paper_fz_text = "" if paper_fz is None else f"−{paper_fz:g} N"
        out.append(f"| {f['d50_mm']:g} mm | {f['domain']} | {f['particles']} | "
                   f"{beside(quantity(f['bulk_kN_m3'], 2, 'kN/m³'), number(paper_bulk))} | {step} | "
                   f"{beside(quantity(f['min_fz_N'], 1, 'N'), paper_fz_text)} | {seconds(f['min_fz_time_s'])} | "
                   f"{seconds(f['push_end_s'])} | {recorded} | {number(f['wall_s_per_s'], 0)} |")
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+", metavar="D50_MM=RUN_DIR")
    p.add_argument("--out", type=Path, help="write the table here (default: stdout)")
    a = p.parse_args()
    runs = []
    for arg in a.runs:
        d50, sep, path = arg.partition("=")
        run_dir = Path(path)
        if not sep:
            print(f"grain-size-trend: {arg}: not D50_MM=RUN_DIR", file=sys.stderr)
            return 2
        if not (run_dir / "run.json").exists() or not (run_dir / "forces.csv").exists():
            print(f"grain-size-trend: {run_dir}: no run.json and forces.csv yet: its dig has not started",
                  file=sys.stderr)
            runs.append(not_started(float(d50)))
            continue
        runs.append(figures(float(d50), run_dir))
    text = table(runs)
    if a.out:
        a.out.write_text(text)
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
