#!/usr/bin/env bash
# The grain-size trend of series 9 (docs/validation.md, section 5): the paper's D50 14 mm on the
# full domain (series 9 itself, shared with scripts/paper-series.sh) and on the half domain, and
# 11 and 9 mm on the half domain (scenes/grain-size/), each on its own pile, the first 5 s of the
# dig; then the table of scripts/grain-size-trend.py. `bucketdem campaign` resumes what a killed
# run left, so giving the same command again goes on where it stopped. Cost, one thread a run
# (the scenes' steps, docs/validation.md, section 5): the piles about 1 h (14 mm), 3.3 h (11 mm)
# and 8 h (9 mm), their digs about 0.5, 1.8 and 5 h; series 9 40 min on two threads. Each
# arm is on a pile of its own, which its run makes first: with --jobs 2 --threads-per-run 1
# two arms go side by side from pile to dig.
# Further arguments go to both campaigns (e.g. --jobs 1 --threads-per-run 2).
# Usage: scripts/grain-size-trend.sh [CAMPAIGN OPTIONS]   (BUCKETDEM_PAPER_DIR, default output/paper;
#        BUCKETDEM_GRAIN_SIZE_DIR, default output/grain-size)
set -euo pipefail
cd "$(dirname "$0")/.."
paper=${BUCKETDEM_PAPER_DIR:-output/paper}
out=${BUCKETDEM_GRAIN_SIZE_DIR:-output/grain-size}
build/bucketdem campaign scenes/grain-size/*.yaml --out "$out" --set render.enabled=true "$@"
build/bucketdem campaign scenes/series/series-9.yaml --out "$paper" --set render.enabled=true "$@"
python3 scripts/grain-size-trend.py 14="$paper/series-9" 14="$out/series-9-d14-half" 11="$out/series-9-d11" \
  9="$out/series-9-d09" --out "$out/trend.md"
echo "grain-size-trend: $out/trend.md"
