#!/usr/bin/env bash
# Configures and builds bucketdem into build/ (Release, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUCKETDEM_WERROR=ON >/dev/null
cmake --build build -j "$(nproc)"
