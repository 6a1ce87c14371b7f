#!/usr/bin/env bash
# Makes the synthetic "measured" dataset shipped in scenes/measured/ (labelled synthetic in
# its metadata): a truth run of scenes/small-dig.yaml on its own pile (seed 21) with a bucket
# friction of 24 deg instead of the model's 35, read by load cells with a +6 N offset on the
# vertical cell, 0.5 N noise and three spikes. The truth is in small-dig-rig.truth.json (the
# analysis never reads it). Re-run only to change the dataset: it is committed.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/bucketdem}
work=$(mktemp -d)
"$bin" synthesize --scene scenes/small-dig.yaml --seed 21 \
  --effect interface_friction=24 --effect sensor_offset.fz=6 --noise-N 0.5 --spikes 3 \
  --out scenes/measured/small-dig-rig.csv --truth-run "$work/truth" --cache "$work/cache" --threads 1
rm -rf "$work"
