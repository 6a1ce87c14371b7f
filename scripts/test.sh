#!/usr/bin/env bash
# Installs what is missing, builds and runs the test suite, then fuzzes the input readers
# BUCKETDEM_FUZZ_SECONDS a target (scripts/fuzz.sh; default 20, 0: none). The cold sanitized
# build of the fuzz targets took 88 s on two cores (132 s user), the seven targets 140 s more.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
seconds=${BUCKETDEM_FUZZ_SECONDS:-20}
[ "$seconds" = 0 ] || scripts/fuzz.sh "$seconds"
