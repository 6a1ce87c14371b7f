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
echo "install test: ok"
