#!/usr/bin/env bash
# Installs what is missing, builds and runs the test suite, then fuzzes the input readers
# repeatably, at most BUCKETDEM_FUZZ_SECONDS s a target (scripts/fuzz.sh; default 15, 0: no
# fuzzing; the same inputs on every run). The cold
# sanitized build of the fuzz targets takes about 90 s on two cores, the seven targets 110 s more.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
seconds=${BUCKETDEM_FUZZ_SECONDS:-15}
[ "$seconds" = 0 ] || BUCKETDEM_FUZZ_REPEATABLE=1 scripts/fuzz.sh "$seconds"
