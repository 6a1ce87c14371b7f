#!/usr/bin/env python3
"""How much the slope study's answer depends on how a slope is read off a pile
(docs/validation.md, section 1): per arm, mean +- standard error over seeds of three
estimators applied to each pile's surface profile (pile.json's surface_profile_m,
scripts/slope-study.sh --remeasure):
  band 20-80 %: the least-squares line through the columns between 20 % and 80 % of H
                (bucketdem's own, pile.json's slope_deg);
  band 35-65 %: the same through the middle of the face only;
  steepest:     the steepest least-squares line through five neighbouring columns (0.15 m of
                the 20 mm grains' face) between 10 % and 90 % of H (what an eye reading the
                face's steepest part sees);
  straight:     what "steepest" reads on a straight face at the band 20-80 % line with the
                pile's own scatter about it (its rms residual, Gaussian; 400 draws a pile):
                the part of "steepest" that the grains' roughness alone makes.
Markdown on stdout."""
import argparse
import json
import math
import pathlib
import random
import statistics


def line_angle_deg(points):
    n = len(points)
    sx = sum(x for x, _ in points)
    sz = sum(z for _, z in points)
    sxx = sum(x * x for x, _ in points)
    sxz = sum(x * z for x, z in points)
    slope = (n * sxz - sx * sz) / (n * sxx - sx * sx)
    return math.degrees(math.atan(abs(slope)))


def band_deg(profile, height_m, lo, hi):
    used = [(x, z) for x, z in profile if lo * height_m <= z <= hi * height_m]
    return line_angle_deg(used) if len(used) >= 3 else float("nan")


def steepest_deg(profile, height_m):
    best = float("nan")
    for k in range(len(profile) - 4):
        window = profile[k:k + 5]
        if all(0.1 * height_m <= z <= 0.9 * height_m for _, z in window):
            angle = line_angle_deg(window)
            best = angle if math.isnan(best) else max(best, angle)
    return best


def straight_face_steepest_deg(pile, draws=400):
    profile, height_m = pile["surface_profile_m"], pile["height_m"]
    tan = math.tan(math.radians(pile["slope_deg"]))
    used = [(x, z) for x, z in profile if 0.2 * height_m <= z <= 0.8 * height_m]
    if len(used) < 3:
        return float("nan")
    x0 = statistics.fmean(x for x, _ in used)
    z0 = statistics.fmean(z for _, z in used)
    rng = random.Random(int(pile["key"], 16))
    total = 0.0
    for _ in range(draws):
        face = [(x, z0 + tan * (x - x0) + rng.gauss(0.0, pile["slope_rms_residual_m"])) for x, _ in profile]
        total += steepest_deg(face, height_m)
    return total / draws


ESTIMATORS = {
    "band 20-80 %": lambda p, h: band_deg(p, h, 0.2, 0.8),
    "band 35-65 %": lambda p, h: band_deg(p, h, 0.35, 0.65),
    "steepest": steepest_deg,
}


def mean_se(values):
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return "–"
    m = statistics.fmean(values)
    if len(values) < 2:
        return f"{m:.1f} (1 pile)"
    return f"{m:.1f} ± {statistics.stdev(values) / math.sqrt(len(values)):.1f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=pathlib.Path, help="the study's folder (slope-study.sh --out)")
    parser.add_argument("--arms", nargs="+", required=True, help="arms in the table's order")
    args = parser.parse_args()
    print("| arm | piles with a profile | " + " | ".join(f"{name} (deg)" for name in ESTIMATORS) + " | straight (deg) |")
    print("|---|---|" + "---|" * (len(ESTIMATORS) + 1))
    for arm in args.arms:
        piles = []
        for f in sorted((args.dir / arm).glob("seed-*/pile.json"), key=lambda p: int(p.parent.name[5:])):
            pile = json.loads(f.read_text())
            if "surface_profile_m" in pile:
                piles.append(pile)
        cells = [mean_se([estimate(p["surface_profile_m"], p["height_m"]) for p in piles])
                 for estimate in ESTIMATORS.values()]
        cells.append(mean_se([straight_face_steepest_deg(p) for p in piles]))
        print(f"| {arm} | {len(piles)} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
