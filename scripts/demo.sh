#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: the demo scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
# until `bucketdem run scenes/demo.yaml` exists (issue 3), the main job is the engine benchmark
mkdir -p output/demo
build/bucketdem bench --particles 2000 --threads "$(nproc)" --steps 200 --png output/demo/bed.png
echo "demo: picture of the settled bed in output/demo/bed.png"
