#!/usr/bin/env bash
# Kills a run with SIGKILL once it has written a checkpoint, resumes it (on another
# thread count), and requires the resumed run's forces.csv to be byte-identical to the
# uninterrupted run's (made by run.reduced_dig in WORK/dig, 2 threads). The killed run
# stops its dig at 1.5 s (about 110 s; 3 s would cost 210 s of CI's critical path): its
# rows are the first rows of the full run's. A copy of the killed run with a damaged
# checkpoint must be refused on resume.
# Usage: kill_and_resume.sh BUCKETDEM SCENE WORK
set -euo pipefail
bin=$1 scene=$2 work=$3
dir=$work/killed
rm -rf "$dir"
"$bin" run "$scene" --out "$dir" --cache "$work/cache" --threads 2 --quiet \
  --set output.checkpoint_interval_s=2 --set dig.duration_s=1.5 &
pid=$!
# wait for a checkpoint taken with the bucket well into the pile (0.6 s of push at 0.1 m/s)
for _ in $(seq 1 600); do
  if [ -f "$dir/checkpoint.bin" ] && [ -f "$dir/forces.csv" ] && [ "$(wc -l < "$dir/forces.csv")" -gt 60 ]; then break; fi
  if ! kill -0 $pid 2>/dev/null; then echo "the run ended before it could be killed"; exit 1; fi
  sleep 0.5
done
kill -9 $pid
wait $pid 2>/dev/null || true
rows_at_kill=$(wc -l < "$dir/forces.csv")
echo "killed with $rows_at_kill lines in forces.csv"
# a copy of the killed run with 16 bytes of its checkpoint overwritten is refused (exit 3,
# the file named), where it corrupted the heap before the checkpoints had a CRC-32
corrupt=$work/killed-corrupt
rm -rf "$corrupt"
cp -r "$dir" "$corrupt"
size=$(stat -c %s "$corrupt/checkpoint.bin")
printf '\xde\xad\xbe\xef\xde\xad\xbe\xef\xde\xad\xbe\xef\xde\xad\xbe\xef' |
  dd of="$corrupt/checkpoint.bin" bs=1 seek=$((size / 2)) conv=notrunc status=none
rc=0
"$bin" run --resume "$corrupt" --cache "$work/cache" --threads 1 --quiet 2> "$corrupt.err" || rc=$?
[ "$rc" -eq 3 ] || { echo "a corrupt checkpoint gave exit $rc, not 3:"; cat "$corrupt.err"; exit 1; }
head -n 1 "$corrupt.err" | grep -qF "$corrupt/checkpoint.bin" ||
  { echo "the message does not name the checkpoint:"; cat "$corrupt.err"; exit 1; }
echo "corrupt checkpoint refused: $(head -n 1 "$corrupt.err")"
"$bin" run --resume "$dir" --cache "$work/cache" --threads 1 --quiet
lines=$(wc -l < "$dir/forces.csv")
[ "$lines" -gt "$rows_at_kill" ] || { echo "the resumed run added no rows"; exit 1; }
head -n "$lines" "$work/dig/forces.csv" | cmp - "$dir/forces.csv"
echo "resumed run: forces.csv identical to the uninterrupted run's ($(wc -l < "$dir/forces.csv") lines)"
# resuming the finished run leaves it as it is (it made the whole dig again before)
cp "$dir/forces.csv" "$work/forces-after-resume.csv"
again=$("$bin" run --resume "$dir" --cache "$work/cache" --threads 1 --quiet)
echo "$again" | grep -q "nothing to resume" || { echo "a complete run was resumed: $again"; exit 1; }
cmp "$work/forces-after-resume.csv" "$dir/forces.csv"
