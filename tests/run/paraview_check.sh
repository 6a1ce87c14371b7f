#!/usr/bin/env bash
# A short dig of the small scene, its snapshots opened in ParaView by
# scripts/paraview-check.sh (pvpython). Exits 77 (skipped) where pvpython is not installed.
# Usage: paraview_check.sh BUCKETDEM SCENE WORK
set -euo pipefail
bin=$1 scene=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
command -v pvpython >/dev/null || { echo "no pvpython: skipped"; exit 77; }
rm -rf "$work"
mkdir -p "$work"
"$bin" run "$scene" --out "$work/dig" --cache "$work/cache" --threads 2 --quiet \
  --set dig.duration_s=1.4 --set output.snapshot_interval_s=0.5
out=$("$here/../../scripts/paraview-check.sh" "$work/dig")
echo "$out"
# three snapshots (0, 0.5 and 1 s) in each collection, as the run wrote them
for series in dig contacts bucket; do
  echo "$out" | grep -q "^$series.pvd: 3 time steps (0 to 1" || { echo "ParaView did not read 3 times of $series.pvd"; exit 1; }
done
