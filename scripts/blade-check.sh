#!/usr/bin/env bash
# The blade check of docs/validation.md (section 6): the shear tests of the paper's grains
# (scenes/shear/: phi in the split box, delta on the bucket material, each at two normal
# stresses and with a second specimen at the lower one), the flat blade through the level bed at three cutting depths (scenes/blade/),
# then the comparison with the fundamental earthmoving equation (scripts/blade-forces.py).
#
#   scripts/blade-check.sh [--jobs N] [--out DIR]
#
# The bed is made once (pile.mode bed, cached in output/cache/piles with a partial
# checkpoint, so a killed check is resumed by running it again: finished steps are kept);
# every run is on one thread, niced, --jobs of them side by side (default 1). Writes
# DIR/shear/*/shear.json, DIR/d006|d009|d012/ (run folders) and DIR/blade-check.md
# (default DIR: output/blade-check).
set -euo pipefail
cd "$(dirname "$0")/.."

jobs=1
out=output/blade-check
bucketdem=${BUCKETDEM:-build/bucketdem}
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n 2,13p "$0"; exit 0 ;;
    *) echo "blade-check.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
mkdir -p "$out/shear"

# one line per step: its output (skipped when there) and its command
steps() {
  echo "$out/shear/box-h014/shear.json shear scenes/shear/box.yaml --out $out/shear/box-h014"
  echo "$out/shear/box-h020/shear.json shear scenes/shear/box.yaml --set shear.height_m=0.20 --out $out/shear/box-h020"
  echo "$out/shear/plate-h008/shear.json shear scenes/shear/plate.yaml --out $out/shear/plate-h008"
  echo "$out/shear/plate-h016/shear.json shear scenes/shear/plate.yaml --set shear.height_m=0.16 --out $out/shear/plate-h016"
  # a second specimen of each at the lower stress: the scatter between specimens
  echo "$out/shear/box-h014-s2/shear.json shear scenes/shear/box.yaml --set seed=2 --out $out/shear/box-h014-s2"
  echo "$out/shear/plate-h008-s2/shear.json shear scenes/shear/plate.yaml --set seed=2 --out $out/shear/plate-h008-s2"
  # the first makes the bed; the others wait for it in the cache (one --jobs slot each)
  for d in d012 d009 d006; do
    echo "$out/$d/run.json run scenes/blade/$d.yaml --force --out $out/$d"
  done
}

run_step() {
  local done_file=$1; shift
  if [ -f "$done_file" ] && { [[ $done_file != */run.json ]] || grep -q '"complete": true' "$done_file"; }; then
    echo "blade-check: $done_file exists, skipped"
    return
  fi
  local log="$out/$(basename "$(dirname "$done_file")").log"
  echo "blade-check: bucketdem $*  (log $log)"
  nice -n 5 "$bucketdem" "$@" --threads 1 > "$log" 2>&1
}
export -f run_step
export out bucketdem

# the bed first, alone, so that the blade runs side by side do not make it twice
nice -n 5 "$bucketdem" run scenes/blade/d012.yaml --pile-only --force --out "$out/bed" --threads 1 > "$out/bed.log" 2>&1
steps | xargs -P "$jobs" -L 1 bash -c 'run_step "$@"' _
# the windows of travel of docs/validation.md's table
for window in "0 0.01" "0.02 0.05" "0.05 0.10" "0.10 0.20"; do
  # shellcheck disable=SC2086
  python3 scripts/blade-forces.py "$out"/d0*/ --phi "$out"/shear/box-*/shear.json \
    --delta "$out"/shear/plate-*/shear.json --window $window
  echo
done > "$out/blade-check.md"
cat "$out/blade-check.md"
