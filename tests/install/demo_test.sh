#!/usr/bin/env bash
# usage: demo_test.sh CMAKE BUILD_DIR SOURCE_DIR
# The whole demo as a user runs it after installing: cmake --install into a temporary prefix,
# the source tree and the build folder out of sight (without_source.sh), then
# P/bin/bucketdem-demo from a folder under /tmp, with its default output folder and pile cache.
set -euo pipefail
cmake=$1 build=$2 source=$3
work=$(mktemp -d /tmp/bucketdem-demo-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
here=$(dirname "$(readlink -f "$0")")
"$cmake" --install "$build" --prefix "$work/prefix" >/dev/null
mkdir "$work/empty" "$work/elsewhere"
cd "$work/elsewhere"
unset BUCKETDEM_DATA_DIR BUCKETDEM_ASSETS
export XDG_CACHE_HOME=$work/xdg-cache  # the demo's default pile cache, ~/.cache/bucketdem, kept in $work
start=$(date +%s)
status=0
bash "$here/without_source.sh" "$source" "$build" "$work/empty" "$work/prefix/bin/bucketdem-demo" --threads 2 \
  >"$work/demo.txt" 2>&1 || status=$?
[ "$status" = 77 ] && { cat "$work/demo.txt"; exit 77; }
[ "$status" = 0 ] || { tail -30 "$work/demo.txt"; echo "demo test: the installed demo failed" >&2; exit 1; }
echo "demo test: the installed demo ran in $(($(date +%s) - start)) s with $source and $build out of sight"
compgen -G "$XDG_CACHE_HOME/bucketdem/piles/pile-*.ckpt" >/dev/null ||
  { echo "demo test: no pile in the default cache $XDG_CACHE_HOME/bucketdem" >&2; exit 1; }
bash "$here/check_demo.sh" "$work/elsewhere/bucketdem-demo" full
echo "demo test: ok"
