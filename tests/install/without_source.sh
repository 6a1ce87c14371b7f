#!/usr/bin/env bash
# usage: without_source.sh SOURCE BUILD EMPTY COMMAND [ARG ...]
# Runs COMMAND in a private mount namespace where the empty folder EMPTY lies over the source
# tree and over the build folder (the real ones are untouched), so that every path the binary
# was built with is gone, as if both had been moved away. Exit 77 (the test is skipped) where
# no mount namespace can be made (unshare --mount needs root).
set -euo pipefail
source=$1 build=$2 empty=$3
shift 3
if ! unshare --mount --propagation private true 2>/dev/null; then
  echo "install test: no mount namespace here (unshare --mount needs root): the moved-away run is skipped"
  exit 77
fi
exec unshare --mount --propagation private bash -c '
  set -euo pipefail
  source=$1 build=$2 empty=$3
  shift 3
  mount --bind "$empty" "$source"
  case "$build" in "$source"/*) ;; *) mount --bind "$empty" "$build" ;; esac
  [ -z "$(ls -A "$source")" ] || { echo "the source tree is still visible"; exit 1; }
  exec "$@"' without_source "$source" "$build" "$empty" "$@"
