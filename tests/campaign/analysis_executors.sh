#!/usr/bin/env bash
# The commands that spend re-simulations, through every executor: a diagnosis made in
# this process, with two runs side by side (--jobs 2) and as Slurm job arrays of a real
# one-node cluster (started here, stopped at the end) writes the same diagnosis.json; so do
# a calibration in this process and on Slurm, and a repose calibration whose piles are
# Slurm tasks. Each executor has its own runs folder, so each makes its runs itself.
# Usage: analysis_executors.sh BUCKETDEM SOURCE_DIR WORK
set -euo pipefail
bin=$1 src=$2 work=$3
source "$(dirname "$0")/one_node_cluster.sh"
scene=$src/scenes/small-dig.yaml
dig=(--set dig.duration_s=2)
for seed in 1 2; do
  "$bin" run "$scene" "${dig[@]}" --set seed=$seed --out "$work/base-$seed" --cache "$work/cache" --threads 1 --quiet
done
"$bin" synthesize --from "$work/base-1" --out "$work/offset.csv" --effect sensor_offset.fz=40 --seed 3
diagnose() {  # NAME EXECUTOR-OPTIONS...
  local name=$1
  shift
  "$bin" diagnose --measured "$work/offset.csv" --runs "$work/base-1" "$work/base-2" --scene "$scene" \
    --candidates sensor_offset,interface_friction --probe-piles 2 --probe-extensions 0 \
    --out "$work/diagnose-$name" --cache "$work/cache" "$@" 2> "$work/diagnose-$name.err"
}
diagnose in-process --threads 1
diagnose local --jobs 2 --threads 1
diagnose slurm --executor slurm --poll-s 1
grep -q "submitted as Slurm job array" "$work/diagnose-slurm.err"
# the screening's four runs at once, then the confirmation's three new piles at once
grep -q "making 4 runs" "$work/diagnose-local.err"
grep -q "making 3 runs" "$work/diagnose-local.err"
for name in local slurm; do
  [ "$(ls -d "$work/diagnose-$name"/runs/run-* | wc -l)" -eq 7 ] || { echo "diagnose $name: not 7 runs made"; exit 1; }
  cmp "$work/diagnose-in-process/diagnosis.json" "$work/diagnose-$name/diagnosis.json"
done
grep -q '"simulation_runs": 9' "$work/diagnose-slurm/diagnosis.json"
echo "diagnose: the same diagnosis.json in this process, side by side and on Slurm"

"$bin" synthesize --scene "$scene" --seed 5 "${dig[@]}" --effect interface_friction=20 --out "$work/friction.csv" \
  --cache "$work/cache" --threads 1 > /dev/null 2>&1
calibrate() {  # NAME EXECUTOR-OPTIONS...
  local name=$1
  shift
  "$bin" calibrate --measured "$work/friction.csv" --scene "$scene" "${dig[@]}" --set seed=1 \
    --param interface_friction --max-runs 3 --out "$work/calibrate-$name" --cache "$work/cache" "$@" \
    2> "$work/calibrate-$name.err"
}
calibrate in-process --threads 1
calibrate slurm --executor slurm --poll-s 1
grep -q "submitted as Slurm job array" "$work/calibrate-slurm.err"
cmp "$work/calibrate-in-process/calibration.json" "$work/calibrate-slurm/calibration.json"
echo "calibrate: the same calibration.json in this process and on Slurm"

repose=(calibrate-repose "$scene" --max-trials 2 --threads 1)
"$bin" "${repose[@]}" --cache "$work/cache-repose-local" --json "$work/repose-in-process.json" > /dev/null 2>&1 || true
"$bin" "${repose[@]}" --cache "$work/cache-repose-slurm" --json "$work/repose-slurm.json" --executor slurm --poll-s 1 \
  > /dev/null 2> "$work/repose-slurm.err" || true
grep -q "submitted as Slurm job array" "$work/repose-slurm.err"
[ "$(ls "$work/cache-repose-slurm/tasks/logs" | wc -l)" -eq 2 ] || { echo "calibrate-repose: not 2 pile tasks"; exit 1; }
cmp "$work/repose-in-process.json" "$work/repose-slurm.json"
echo "calibrate-repose: the same trials with its piles made as Slurm tasks"
