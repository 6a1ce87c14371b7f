#!/usr/bin/env bash
# A CSV-trajectory dig (the small dig) killed with SIGKILL after its first checkpoint,
# after a middle one and near its end, each time resumed on 2 threads: every resumed
# forces.csv is byte-identical to the uninterrupted run's on 1 thread. (The resumed run
# once took the bucket's pose from the trajectory at (time - start), which differs in
# the last bit from the loop's (t + dt): the records parted from the first resumed row.)
# The snapshots too (grains, contact network, bucket, the .pvd collections) are the same
# files byte for byte.
# Usage: kill_and_resume_trajectory.sh BUCKETDEM SCENE WORK
set -euo pipefail
bin=$1 scene=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
common=(--cache "$work/cache" --quiet --set output.checkpoint_interval_s=0.5)
"$bin" run "$scene" --out "$work/whole" --threads 1 "${common[@]}" > /dev/null
total=$(wc -l < "$work/whole/forces.csv")
# starts the run in $dir and kills it once forces.csv has more than $kill_at rows and a
# checkpoint is there; false if the run ended first (a loaded machine can miss the
# window between the last checkpoint and the end)
run_and_kill() {
  rm -rf "$dir"
  "$bin" run "$scene" --out "$dir" --threads 1 "${common[@]}" > /dev/null &
  pid=$!
  until [ -f "$dir/checkpoint.bin" ] && [ -f "$dir/forces.csv" ] && [ "$(wc -l < "$dir/forces.csv")" -gt "$kill_at" ]; do
    kill -0 $pid 2>/dev/null || return 1
    sleep 0.05
  done
  kill -9 $pid
  wait $pid 2>/dev/null || true
}
for fraction in 15 50 85; do
  dir=$work/killed-$fraction
  kill_at=$((total * fraction / 100))
  run_and_kill || run_and_kill || { echo "the run ended twice before it could be killed at $kill_at rows"; exit 1; }
  echo "killed at $(wc -l < "$dir/forces.csv") of $total lines"
  "$bin" run --resume "$dir" --cache "$work/cache" --threads 2 --quiet > /dev/null
  cmp "$work/whole/forces.csv" "$dir/forces.csv"
  diff -r "$work/whole/snapshots" "$dir/snapshots" > /dev/null ||
    { echo "killed at $fraction %: the resumed run's snapshots differ from the uninterrupted run's"; exit 1; }
done
[ "$(ls "$work/whole/snapshots" | wc -l)" -ge 6 ] || { echo "too few snapshots: $(ls "$work/whole/snapshots")"; exit 1; }
echo "every resumed run: forces.csv and snapshots/ identical to the uninterrupted run's ($total lines)"
