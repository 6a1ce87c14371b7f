#!/usr/bin/env bash
# Installs what is missing, builds and runs the test suite; with BUCKETDEM_FUZZ_SECONDS=N it
# then fuzzes the input readers N s a target (scripts/fuzz.sh; default 0: off while the
# checkpoint target's open finding, a bool field loaded from arbitrary bytes, is unfixed).
# The cold sanitized build of the fuzz targets takes 88 s on two cores, 20 s a target 140 s more.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
seconds=${BUCKETDEM_FUZZ_SECONDS:-0}
[ "$seconds" = 0 ] || scripts/fuzz.sh "$seconds"
