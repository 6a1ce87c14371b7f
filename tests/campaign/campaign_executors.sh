#!/usr/bin/env bash
# bucketdem campaign through both executors: two small digs run side by side on this
# machine and as a job array of a real one-node Slurm (munged, slurmctld, slurmd started
# here, stopped at the end) give byte-identical forces.csv and the same state hashes, and
# each task's log shows its stages; a pile two scenes share is made once, by a task of its
# own, and a pile one scene needs by that scene's run; a complete campaign submits nothing
# again; one stopped by SIGINT resumes; a task that fails is reported with its log, exit 1,
# and is run once more with --retry.
# Usage: campaign_executors.sh BUCKETDEM SOURCE_DIR WORK
set -euo pipefail
bin=$1 src=$2 work=$3
source "$(dirname "$0")/one_node_cluster.sh"
scenes=("$src/scenes/small-dig.yaml" "$src/scenes/small-dig-fine.yaml")
short=(--set dig.duration_s=0.5)
"$bin" campaign "${scenes[@]}" "${short[@]}" --jobs 2 --out "$work/local" --cache "$work/cache-local"
"$bin" campaign "${scenes[@]}" "${short[@]}" --executor slurm --poll-s 1 --out "$work/slurm" --cache "$work/cache-slurm"
for name in small-dig small-dig-fine; do
  cmp "$work/local/$name/forces.csv" "$work/slurm/$name/forces.csv"
  [ "$(grep state_hash "$work/local/$name/run.json")" = "$(grep state_hash "$work/slurm/$name/run.json")" ]
done
# campaign.json: the same runs, states and hashes (the folders and the executor's name differ)
python3 - "$work/local/campaign.json" "$work/slurm/campaign.json" <<'PY'
import json, sys
def runs(path):
    return [(r["scene"], r["state"], r["complete"], r.get("state_hash")) for r in json.load(open(path))["runs"]]
local, slurm = runs(sys.argv[1]), runs(sys.argv[2])
assert len(local) == 2 and all(r[2] and r[3] for r in local), local
assert local == slurm, (local, slurm)
PY
# each task's log shows its progress: its stages as they start; the two scenes' piles differ,
# so each run made its own in its task, and no pile task ran before them
for dir in local slurm; do
  for name in small-dig small-dig-fine; do
    grep -q "^bucketdem: dig csv" "$work/$dir/logs/$name.log"
    grep -q "^bucketdem: pile: no pile in the cache" "$work/$dir/logs/$name.log"
  done
  if ls "$work/$dir/logs" | grep -q '^pile-'; then echo "$dir: a pile task for a pile one run needs"; exit 1; fi
done
echo "local and slurm: the same forces.csv, state hashes and campaign.json runs; progress in the logs"
# two scenes on one pile: it is made once, by a task of its own, before both runs
"$bin" campaign "${scenes[0]}" "$src/scenes/small-dig-through.yaml" "${short[@]}" --jobs 2 --out "$work/shared" \
  --cache "$work/cache-shared"
[ "$(ls "$work/shared/logs" | grep -c '^pile-')" -eq 1 ] || { echo "shared pile: not one pile task"; exit 1; }
for name in small-dig small-dig-through; do grep -q "^bucketdem: pile: reusing" "$work/shared/logs/$name.log"; done
echo "a pile two runs share: one pile task, both runs reuse it"
again=$("$bin" campaign "${scenes[@]}" "${short[@]}" --executor slurm --poll-s 1 --out "$work/slurm" --cache "$work/cache-slurm" 2>&1)
if grep -q submitted <<< "$again"; then echo "a complete campaign was submitted again: $again"; exit 1; fi
# a local campaign stopped by SIGINT part-way stops its run (which keeps its checkpoint);
# the same command resumes it, and the record is the uninterrupted one's
slow=(--set dig.duration_s=2 --set output.checkpoint_interval_s=0.5)
"$bin" campaign "${scenes[0]}" "${slow[@]}" --out "$work/stopped" --cache "$work/cache-local" > "$work/stopped.log" 2>&1 &
campaign=$!
until [ -f "$work/stopped/small-dig/checkpoint.bin" ] && [ "$(wc -l < "$work/stopped/small-dig/forces.csv")" -gt 50 ]; do
  kill -0 $campaign 2>/dev/null || { echo "the campaign ended before it could be stopped"; cat "$work/stopped.log"; exit 1; }
  sleep 0.05
done
kill -INT $campaign
code=0
wait $campaign || code=$?
[ "$code" -eq 1 ] || { echo "a stopped campaign gave exit $code, not 1"; exit 1; }
grep -q "small-dig: signal 2" "$work/stopped.log"
"$bin" campaign "${scenes[0]}" "${slow[@]}" --out "$work/stopped" --cache "$work/cache-local"
"$bin" run "${scenes[0]}" "${slow[@]}" --out "$work/whole" --cache "$work/cache-local" --quiet > /dev/null
cmp "$work/whole/forces.csv" "$work/stopped/small-dig/forces.csv"
echo "a stopped campaign resumed: the uninterrupted record"
# a run folder that is a file: the campaign starts the run, the run cannot write (exit 5)
mkdir -p "$work/failing"
echo "not a folder" > "$work/failing/small-dig"
set +e
failed=$("$bin" campaign "${scenes[0]}" "${short[@]}" --executor slurm --poll-s 1 --retry \
  --out "$work/failing" --cache "$work/cache-slurm" 2>&1)
code=$?
set -e
echo "$failed"
[ "$code" -eq 1 ] || { echo "a failed run gave exit $code, not 1"; exit 1; }
grep -q "running them once more" <<< "$failed"
grep -q "small-dig: FAILED" <<< "$failed"
grep -q "failing/small-dig" "$work/failing/logs/small-dig.log"
echo "a failed task: exit 1, retried once, its log named"
