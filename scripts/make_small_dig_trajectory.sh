#!/usr/bin/env bash
# Makes the small dig's programmed bucket path, scenes/small-dig-trajectory.csv: the
# operator model's path on the small pile of seed 1 (push at 0.1 m/s to 400 N, then curl
# 20 deg/s about the hinge while lifting at 0.06 m/s, cutting edge 5 mm above the floor),
# sampled every 0.1 s until it holds, after 0.5 s more of approach in the air. Re-run only to
# change the path: it is committed, and every run of scenes/small-dig.yaml follows it.
# Environment, for experiments: EDGE_Z_M (the edge's height, m), TRAJECTORY_OUT (another file).
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/bucketdem}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$bin" run scenes/small-dig.yaml --quiet --threads 1 --cache "$work/cache" --out "$work/operator" \
  --set seed=1 --set trajectory.kind=operator --set trajectory.start.z_m="${EDGE_Z_M:-0.005}" \
  --set trajectory.operator.push_speed_m_s=0.1 --set trajectory.operator.force_limit_N=400 \
  --set trajectory.operator.rotate_rate_deg_s=20 --set trajectory.operator.lift_speed_m_s=0.06
python3 - "$work/operator/forces.csv" "${TRAJECTORY_OUT:-scenes/small-dig-trajectory.csv}" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
approach_s, approach_m, every_s = 0.5, 0.05, 0.1
poses = [(float(r["absolute_time_s"]), float(r["x_m"]), float(r["z_m"]), float(r["pitch_deg"])) for r in rows]
start = poses[0]
out = ["# The small dig's programmed bucket path (scenes/small-dig.yaml), made by",
       "# scripts/make_small_dig_trajectory.sh: the operator model's path on the small pile of",
       "# seed 1 (push 0.1 m/s to 400 N, curl 20 deg/s about the hinge while lifting 0.06 m/s,",
       "# cutting edge 5 mm above the floor), sampled every 0.1 s until it holds, after 0.5 s",
       "# more of approach in the air. A prescribed path makes every run of the scene follow the same",
       "# poses whatever its pile or physics, so the analysis tests' truths and re-simulations",
       "# share one trajectory.",
       "time_s,x_m,z_m,pitch_deg",
       f"0,{start[1] - approach_m:.5f},{start[2]:.5f},{start[3]:.3f}"]
next_s, last = 0.0, None
for t, x, z, p in poses:
    if t - start[0] + 1e-9 >= next_s:
        pose = f"{x:.5f},{z:.5f},{p:.3f}"
        out.append(f"{t - start[0] + approach_s:.3f},{pose}")
        if pose == last:  # the operator holds: the path ends (the run holds dig.hold_s more)
            break
        last, next_s = pose, next_s + every_s
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
echo "wrote ${TRAJECTORY_OUT:-scenes/small-dig-trajectory.csv}"
