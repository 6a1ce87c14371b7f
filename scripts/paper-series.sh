#!/usr/bin/env bash
# The paper's nine series at full size (scenes/series/), their montages and videos, and the
# validation table: `bucketdem campaign` makes the two piles and the digs, resuming what a
# killed campaign left (docs/campaigns.md), then scripts/paper-validation.py reads the runs,
# and series 1's montage becomes the paper's Figure 10, docs/figure10_series1.png
# (docs/validation.md, section 4).
# A series costs 20-55 min of two cores at the scenes' 1.0e-4 s step (its record ends when the operator
# holds, 3-4.5 s in), after its pile (1-2 h; docs/validation.md, sections 2 and 3).
# Further arguments go to the campaign (e.g. --jobs 2 --threads-per-run 1, or --executor slurm ...).
# Usage: scripts/paper-series.sh [CAMPAIGN OPTIONS]   (BUCKETDEM_PAPER_DIR, default output/paper)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${BUCKETDEM_PAPER_DIR:-output/paper}
build/bucketdem campaign scenes/series/*.yaml --out "$out" --set render.enabled=true "$@"
python3 scripts/paper-validation.py "$out" --out "$out/validation-table.md"
echo "paper-series: $out/validation-table.md, $out/series-N/images/montage.png and dig.mp4"
# Figure 10: six panels spanning series 1's record (the paper's 0-22 s; a record here ends when
# the operator holds), drawn again from the run's snapshots
series1="$out/series-1"
if grep -q '"complete": true' "$series1/run.json" 2>/dev/null; then
  times=$(tail -1 "$series1/forces.csv" | awk -F, '{printf "[%.2f,%.2f,%.2f,%.2f,%.2f,%.2f]", 0, $1/5, 2*$1/5, 3*$1/5, 4*$1/5, $1}')
  build/bucketdem render "$series1" --out "$series1/figure10" --force --set "render.snapshot_times_s=$times"
  cp "$series1/figure10/montage.png" docs/figure10_series1.png
  echo "paper-series: Figure 10 (series 1 at T = $times s) copied to docs/figure10_series1.png"
else
  echo "paper-series: series 1 not run to its end: docs/figure10_series1.png not made"
fi
