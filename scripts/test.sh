#!/usr/bin/env bash
# Installs what is missing, builds and runs the test suite; with BUCKETDEM_FUZZ_SECONDS=N
# it then fuzzes the input readers N seconds a target (scripts/fuzz.sh). Off by default: the
# sanitized clang build of the readers alone takes longer than the suite on two cores.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" -LE long "$@"
seconds=${BUCKETDEM_FUZZ_SECONDS:-0}
[ "$seconds" = 0 ] || scripts/fuzz.sh "$seconds"
