#!/usr/bin/env bash
# Installs what is missing, builds, and runs the test suite (ends with CTest's summary).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
