#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the demo scene (simulation,
# images, video with the live force plot), the small dig against the shipped synthetic
# measurement (video with the measurement overlaid, comparison report), and a diagnosis.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out=output/demo
build/bucketdem run scenes/demo.yaml --out "$out" --force
# the shipped synthetic measurement (scenes/measured/small-dig-rig.csv, labelled synthetic):
# the small dig run with it drawn dashed in the live force plot, then compared with it
measured=scenes/measured/small-dig-rig.csv
build/bucketdem run scenes/small-dig.yaml --out "$out/small-dig" --force --set render.enabled=true --measured "$measured"
build/bucketdem compare --measured "$measured" "$out/small-dig" --out "$out/compare"
# a synthetic "measurement" of the demo's own dig, read by a load cell 12 % too sensitive and
# with a 3 N offset on the vertical cell, noise and two spikes; diagnose must say so
build/bucketdem synthesize --from "$out" --out "$out/measured/rig.csv" \
  --effect sensor_gain=1.12 --effect sensor_offset.fz=3 --noise-N 0.5 --spikes 2 --seed 7
build/bucketdem diagnose --measured "$out/measured/rig.csv" --runs "$out" --out "$out/diagnose"
echo "demo: $out/ holds forces.csv, run.json, pile.json, dig.mp4, images/ (montage.png),"
echo "      snapshots/*.vtp (ParaView); $out/small-dig/dig.mp4 with the measurement overlaid,"
echo "      $out/compare/report.md (small dig vs the measurement), $out/diagnose/report.md"
