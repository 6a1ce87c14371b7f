#!/usr/bin/env bash
# usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR
set -euo pipefail
cmake=$1 build=$2 source=$3
work=$(mktemp -d /tmp/bucketdem-install.XXXXXX)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "install test: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" >/dev/null
exe=$prefix/bin/bucketdem
share=$prefix/share/bucketdem
for f in "$exe" "$share/assets/prototypes.yaml" "$share/assets/bucket.obj" "$share/scenes/base.yaml" \
         "$share/scenes/small-dig.yaml" "$share/shaders" "$prefix/share/doc/bucketdem/LICENSE"; do
  [ -e "$f" ] || fail "$f was not installed"
done

touch "$work/installed"
mkdir "$work/elsewhere"
cd "$work/elsewhere"
unset BUCKETDEM_DATA_DIR BUCKETDEM_ASSETS
# the installed binary takes its data from the prefix, not from the source tree it was built from
version=$("$exe" --version)
echo "$version"
grep -qx "data: $share" <<<"$version" || fail "the installed binary does not use $share"
grep -q "$source" <<<"$version" && fail "the installed binary names the source tree"
# the override wins
[ "$(BUCKETDEM_DATA_DIR=/opt/elsewhere "$exe" --version | sed -n 2p)" = "data: /opt/elsewhere" ] ||
  fail "BUCKETDEM_DATA_DIR is not honoured"

# a bench on the installed prototypes, then the pile of the smallest installed scene (seconds)
"$exe" bench --particles 200 --steps 5 --threads 1 --cache "$work/cache" >bench.txt ||
  fail "bench failed: $(cat bench.txt)"
grep -q "particle-steps" bench.txt || fail "bench printed no throughput: $(cat bench.txt)"
"$exe" run "$share/scenes/small-dig.yaml" --pile-only --quiet --threads 1 --out "$work/run" \
  --cache "$work/cache" ||
  fail "the installed scene did not run"
[ -s "$work/run/pile.json" ] || fail "no pile.json in $work/run"
# nothing was written into the prefix's share folder
[ -z "$(find "$share" -newer "$work/installed" -type f)" ] || fail "a run wrote into $share"

# The source tree and the build folder moved away (without_source.sh: an empty folder laid
# over each), so that every path the binary was built with is gone. There the installed tool
# runs a short rendered dig of the installed scene (the shaders, the bucket mesh and the
# prototypes must all come from the prefix), then the installed demo in its quick mode.
mkdir "$work/empty"
here=$(dirname "$(readlink -f "$0")")
hidden() { bash "$here/without_source.sh" "$source" "$build" "$work/empty" "$@"; }
status=0
hidden "$exe" run "$share/scenes/small-dig.yaml" --quiet --threads 2 --out "$work/dig" --cache "$work/cache" \
  --set dig.duration_s=0.3 --set output.snapshot_interval_s=0.1 --set render.enabled=true \
  --set render.width_px=160 --set render.height_px=120 >"$work/dig.txt" 2>&1 || status=$?
[ "$status" = 77 ] && { cat "$work/dig.txt"; exit 77; }
[ "$status" = 0 ] ||
  fail "the installed tool did not run with the source and build folders moved away: $(cat "$work/dig.txt")"
for f in forces.csv run.json dig.mp4 snapshots/dig-0000.vtp snapshots/dig.pvd; do
  [ -s "$work/dig/$f" ] || fail "the dig with the source moved away wrote no $f: $(cat "$work/dig.txt")"
done
grep -q '"complete": *true' "$work/dig/run.json" || fail "the dig's run.json is not complete"
echo "the installed tool ran a rendered dig with $source and $build out of sight"

# the installed demo's quick mode, into its default folder ./bucketdem-demo (the pile cached above)
hidden "$prefix/bin/bucketdem-demo" --quick --threads 2 --cache "$work/cache" >"$work/demo.txt" 2>&1 ||
  fail "the installed demo (--quick) failed with the source and build folders moved away: $(tail -20 "$work/demo.txt")"
bash "$here/check_demo.sh" "$work/elsewhere/bucketdem-demo" quick || fail "the quick demo's outputs: $(tail -20 "$work/demo.txt")"
echo "the installed demo (--quick) ran with $source and $build out of sight"
[ -z "$(find "$share" -newer "$work/installed" -type f)" ] || fail "the demo wrote into $share"
echo "install test: ok"
