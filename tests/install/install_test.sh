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

# The source tree and the build folder moved away: a private mount namespace lays an empty
# folder over each (the real ones are untouched), so that every path the binary was built
# with is gone. There the installed tool runs a short rendered dig of the installed scene
# (the shaders, the bucket mesh and the prototypes must all come from the prefix).
if ! unshare --mount --propagation private true 2>/dev/null; then
  echo "install test: no mount namespace here (unshare --mount needs root): the moved-away dig is skipped"
  exit 77
fi
mkdir "$work/empty"
{
  echo 'set -euo pipefail'
  echo "mount --bind '$work/empty' '$source'"
  case "$build" in "$source"/*) ;; *) echo "mount --bind '$work/empty' '$build'" ;; esac
  echo "[ -z \"\$(ls -A '$source')\" ] || { echo 'the source tree is still visible'; exit 1; }"
  echo "cd '$work/elsewhere'"
  echo "'$exe' run '$share/scenes/small-dig.yaml' --quiet --threads 2 --out '$work/dig' --cache '$work/cache'" \
       "--set dig.duration_s=0.3 --set output.snapshot_interval_s=0.1 --set render.enabled=true" \
       "--set render.width_px=160 --set render.height_px=120"
} >"$work/moved-away.sh"
unshare --mount --propagation private bash "$work/moved-away.sh" >"$work/dig.txt" 2>&1 ||
  fail "the installed tool did not run with the source and build folders moved away: $(cat "$work/dig.txt")"
for f in forces.csv run.json dig.mp4 snapshots/dig-0000.vtp snapshots/dig.pvd; do
  [ -s "$work/dig/$f" ] || fail "the dig with the source moved away wrote no $f: $(cat "$work/dig.txt")"
done
grep -q '"complete": *true' "$work/dig/run.json" || fail "the dig's run.json is not complete"
echo "the installed tool ran a rendered dig with $source and $build out of sight"
echo "install test: ok"
