#!/usr/bin/env bash
# bucketdem campaign through both executors: two small digs run side by side on this
# machine and as a job array of a real one-node Slurm (munged, slurmctld, slurmd started
# here, stopped at the end) give byte-identical forces.csv and the same state hashes; a
# complete campaign submits nothing again; a task that fails is reported with its log,
# exit 1, and is run once more with --retry.
# Usage: campaign_executors.sh BUCKETDEM SOURCE_DIR WORK
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
trap '"$src/scripts/slurm-one-node.sh" stop "$work/cluster"' EXIT
eval "$("$src/scripts/slurm-one-node.sh" start "$work/cluster")"
scenes=("$src/scenes/small-dig.yaml" "$src/scenes/small-dig-fine.yaml")
short=(--set dig.duration_s=0.5)
"$bin" campaign "${scenes[@]}" "${short[@]}" --jobs 2 --out "$work/local" --cache "$work/cache-local"
"$bin" campaign "${scenes[@]}" "${short[@]}" --executor slurm --poll-s 1 --out "$work/slurm" --cache "$work/cache-slurm"
for name in small-dig small-dig-fine; do
  cmp "$work/local/$name/forces.csv" "$work/slurm/$name/forces.csv"
  [ "$(grep state_hash "$work/local/$name/run.json")" = "$(grep state_hash "$work/slurm/$name/run.json")" ]
done
echo "local and slurm: the same forces.csv and state hashes"
again=$("$bin" campaign "${scenes[@]}" "${short[@]}" --executor slurm --poll-s 1 --out "$work/slurm" --cache "$work/cache-slurm")
if grep -q submitted <<< "$again"; then echo "a complete campaign was submitted again: $again"; exit 1; fi
# a run folder that is a file: the campaign starts the run, the run cannot write (exit 5)
mkdir -p "$work/failing"
echo "not a folder" > "$work/failing/small-dig"
set +e
failed=$("$bin" campaign "${scenes[0]}" "${short[@]}" --executor slurm --poll-s 1 --retry \
  --out "$work/failing" --cache "$work/cache-slurm")
code=$?
set -e
echo "$failed"
[ "$code" -eq 1 ] || { echo "a failed run gave exit $code, not 1"; exit 1; }
grep -q "running them once more" <<< "$failed"
grep -q "small-dig: FAILED" <<< "$failed"
grep -q "failing/small-dig" "$work/failing/logs/small-dig.log"
echo "a failed task: exit 1, retried once, its log named"
