#!/usr/bin/env python3
"""The slope study's table (scripts/slope-study.sh): per arm the piles made, their slope
(mean +- standard error over seeds, and each seed's), grains, bulk unit weight and
unsettled stages, from DIR/ARM/seed-S/pile.json, as Markdown on stdout; and from each pile's
surface profile where it has one, how far its toe ran past the gate and how far its crest
receded behind it (the gate at x = 0, as in scenes/slope/slice-H023.yaml)."""
import argparse
import json
import math
import pathlib
import statistics


def mean_se(values):
    m = statistics.fmean(values)
    se = statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else float("nan")
    return m, se


def toe_and_crest_m(pile):
    """x of the first column higher than H/10 (the toe) and of the first within 5 % of the
    highest column (the crest), or None without a profile."""
    profile = pile.get("surface_profile_m")
    if not profile:
        return None
    top = max(z for _, z in profile)
    toe = min((x for x, z in profile if z > 0.1 * pile["height_m"]), default=None)
    if toe is None:
        return None
    crest = min(x for x, z in profile if z > 0.95 * top)
    return -toe, crest


def mean_se_text(values, digits):
    if not values:
        return ""
    m, se = mean_se(values)
    return f"{m:.{digits}f} ± {se:.{digits}f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("dir", type=pathlib.Path, help="the study's folder (slope-study.sh --out)")
    parser.add_argument("--arms", nargs="+", required=True, help="arms in the table's order")
    args = parser.parse_args()
    print("| arm | piles | slope (deg, mean ± SE) | slope per seed (deg) | grains | bulk unit weight (kN/m³) "
          "| unsettled stages | toe past the gate (m) | crest behind it (m) | wall per pile (min) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for arm in args.arms:
        piles = []
        for f in sorted((args.dir / arm).glob("seed-*/pile.json"), key=lambda p: int(p.parent.name[5:])):
            j = json.loads(f.read_text())
            piles.append(j.get("pile", j))
        if not piles:
            print(f"| {arm} | 0 | | | | | | | | |")
            continue
        slope, slope_se = mean_se([p["slope_deg"] for p in piles])
        grains, _ = mean_se([p["particles"] for p in piles])
        bulk, bulk_se = mean_se([p["bulk_unit_weight_kN_m3"] for p in piles])
        per_seed = ", ".join(f"{p['slope_deg']:.1f}" for p in piles)
        unsettled = ", ".join(str(p["unsettled_stages"]) for p in piles)
        wall = statistics.fmean(p["generation_wall_s"] for p in piles) / 60.0
        shapes = [s for s in map(toe_and_crest_m, piles) if s]
        toe = mean_se_text([t for t, _ in shapes], 2)
        crest = mean_se_text([c for _, c in shapes], 2)
        print(f"| {arm} | {len(piles)} | {slope:.1f} ± {slope_se:.1f} | {per_seed} | {grains:.0f} | "
              f"{bulk:.2f} ± {bulk_se:.2f} | {unsettled} | {toe} | {crest} | {wall:.0f} |")


if __name__ == "__main__":
    main()
