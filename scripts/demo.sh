#!/usr/bin/env bash
# Installs what is missing, builds, and runs the demo (scripts/bucketdem-demo, the same
# script `cmake --install` puts beside the binary) into output/demo/, the piles cached in
# output/cache/ like every other run of the source tree. Arguments go to bucketdem-demo
# (--quick: the small dig only).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
scripts/bucketdem-demo --bucketdem build/bucketdem --out output/demo --cache output/cache "$@"
