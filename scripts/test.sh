#!/usr/bin/env bash
# Installs what is missing, builds, runs the test suite, then fuzzes the input readers for
# a bounded time (scripts/fuzz.sh; BUCKETDEM_FUZZ_SECONDS per target, 0 to skip).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
seconds=${BUCKETDEM_FUZZ_SECONDS:-20}
[ "$seconds" = 0 ] || scripts/fuzz.sh "$seconds"
