#!/usr/bin/env python3
"""Compares two run.json files field by field but for the figures of wall-clock time, the
thread count of the process that wrote them and the steady-face share (docs/run-output.md): a
resumed run's must equal the uninterrupted run's. Exits 1 naming every other field that differs.
Usage: compare_run_json.py WHOLE/run.json RESUMED/run.json"""
import json
import sys

# measured, not simulated: they differ between any two runs of the same scene
WALL_CLOCK = {"threads", "wall_time_s", "dig_wall_time_s", "particle_steps_per_s", "wall_s_per_simulated_s",
              "render_wall_time_s", "engine.time_split_s"}
# the steady-face records are not in a checkpoint (docs/contact-detection.md): a resumed run
# builds them again over its first steps, so fewer pairs hold one then, the physics the same
PROCESS_HISTORY = {"engine.steady_face_share"}
SKIPPED = WALL_CLOCK | PROCESS_HISTORY


def differences(a, b, path=""):
    if path in SKIPPED:
        return []
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for key in sorted(set(a) | set(b)):
            where = f"{path}.{key}" if path else key
            if key not in a or key not in b:
                if where not in SKIPPED:
                    out.append(f"{where}: only in one of them")
            else:
                out += differences(a[key], b[key], where)
        return out
    return [] if a == b else [f"{path}: {a!r} against {b!r}"]


def main():
    whole, resumed = (json.load(open(f)) for f in sys.argv[1:3])
    found = differences(whole, resumed)
    for line in found:
        print(f"{sys.argv[2]}: {line}")
    sys.exit(1 if found else 0)


main()
