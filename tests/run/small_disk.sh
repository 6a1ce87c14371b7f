#!/usr/bin/env bash
# A run whose output folder lies on a disk too small for its outputs fails at its start
# (exit 5, the folder and the sizes named, no pile made) instead of after its dig: --out is
# on a 1 MB tmpfs mounted in a private user and mount namespace (skipped, exit 77, where
# unshare is not allowed). A run whose outputs fit on a 4 MB one is not refused.
# The pile comes from CACHE (the fixture run.resume_exact_pile).
# Usage: small_disk.sh BUCKETDEM SCENE CACHE WORK
set -euo pipefail
bin=$1 scene=$2 cache=$3 work=$4
rm -rf "$work"
mkdir -p "$work/small" "$work/large"
unshare --user --map-root-user --mount true 2>/dev/null ||
  { echo "no user and mount namespace here: skipped"; exit 77; }
exec unshare --user --map-root-user --mount bash -s "$bin" "$scene" "$cache" "$work" <<'EOF_NS'
set -euo pipefail
bin=$1 scene=$2 cache=$3 work=$4
mount -t tmpfs -o size=1m tmpfs "$work/small"
mount -t tmpfs -o size=4m tmpfs "$work/large"
# the small dig writes about 1.5 MB (3 snapshots of 163 grains, forces.csv, the checkpoint
# twice); the estimate, for the 310 grains of the filled pile box, 4.4 MB
rc=0
"$bin" run "$scene" --out "$work/small/run" --cache "$work/cache" --quiet 2> "$work/err" > /dev/null || rc=$?
[ "$rc" -eq 5 ] || { echo "a run on a 1 MB disk gave exit $rc, not 5:"; cat "$work/err"; exit 1; }
head -n 1 "$work/err" | grep -q "$work/small/run: the disk has .* free; the run writes up to about" ||
  { echo "the message does not name the folder and the sizes:"; cat "$work/err"; exit 1; }
[ ! -e "$work/cache" ] || { echo "the pile was made before the refusal"; exit 1; }
echo "refused at its start: $(head -n 1 "$work/err")"
# without snapshots and with a short dig (the checkpoint the most of it, 1 MB estimated) the
# outputs fit on 4 MB: the check does not refuse a run that fits
"$bin" run "$scene" --out "$work/large/run" --cache "$cache" --quiet --threads 1 \
  --set output.snapshot_interval_s=0 --set dig.duration_s=0.2 > /dev/null
[ -s "$work/large/run/forces.csv" ] || { echo "the run that fits wrote no forces.csv"; exit 1; }
echo "a run without snapshots fits on a 4 MB disk and ran"
EOF_NS
