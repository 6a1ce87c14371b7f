#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the demo scene
# (simulation, images, video, force plot), then an analysis report on it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out=output/demo
build/bucketdem run scenes/demo.yaml --out "$out"
# a synthetic "measurement" of the same dig, read by a load cell 12 % too sensitive
# and with a 3 N offset on the vertical cell, noise and two spikes; diagnose must say so
build/bucketdem synthesize --from "$out" --out "$out/measured/rig.csv" \
  --effect sensor_gain=1.12 --effect sensor_offset.fz=3 --noise-N 0.5 --spikes 2 --seed 7
build/bucketdem compare --measured "$out/measured/rig.csv" "$out" --out "$out/compare"
build/bucketdem diagnose --measured "$out/measured/rig.csv" --runs "$out" --out "$out/diagnose"
echo "demo: $out/ holds forces.csv, run.json, pile.json, dig.mp4, images/ (montage.png),"
echo "      snapshots/*.vtp (ParaView), compare/report.md and diagnose/report.md"
