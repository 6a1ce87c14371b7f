#!/usr/bin/env bash
# The paper's nine series at full size (scenes/series/), their montages and videos, and the
# validation table: `bucketdem campaign` makes the two piles and the digs, resuming what a
# killed campaign left (docs/campaigns.md), then scripts/paper-validation.py reads the runs,
# and series 1's montage becomes the paper's Figure 10, docs/figure10_series1.png
# (docs/validation.md, section 4).
# About 3 h a series on two cores at the scenes' 1.0e-4 s step (docs/validation.md, section 3).
# Further arguments go to the campaign (e.g. --jobs 2 --threads-per-run 1, or --executor slurm ...).
# Usage: scripts/paper-series.sh [CAMPAIGN OPTIONS]   (BUCKETDEM_PAPER_DIR, default output/paper)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${BUCKETDEM_PAPER_DIR:-output/paper}
build/bucketdem campaign scenes/series/*.yaml --out "$out" --set render.enabled=true "$@"
python3 scripts/paper-validation.py "$out" --out "$out/validation-table.md"
echo "paper-series: $out/validation-table.md, $out/series-N/images/montage.png and dig.mp4"
figure10="$out/series-1/images/montage.png"
if [[ -f $figure10 ]]; then
  cp "$figure10" docs/figure10_series1.png
  echo "paper-series: Figure 10 (series 1's montage) copied to docs/figure10_series1.png"
else
  echo "paper-series: no $figure10 (series 1 not run to its end): docs/figure10_series1.png not made"
fi
