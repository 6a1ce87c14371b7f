#!/usr/bin/env bash
# usage: check_demo.sh DIR full|quick
# Checks what bucketdem-demo left in DIR: the main dig's files (the demo scene's, or with
# quick the small dig's), the comparison with the shipped measurement, the synthetic record
# and a diagnosis that names the load cell's hidden gain and offset.
set -euo pipefail
dir=$1 mode=$2
fail() { echo "demo check: $*" >&2; exit 1; }
files=(forces.csv run.json pile.json dig.mp4 compare/report.md measured/rig.csv diagnose/report.md
       diagnose/diagnosis.json)
[ "$mode" = full ] && files+=(images/montage.png snapshots/dig.pvd small-dig/dig.mp4 small-dig/forces.csv)
for f in "${files[@]}"; do
  [ -s "$dir/$f" ] || fail "no $dir/$f"
done
grep -q '"complete": *true' "$dir/run.json" || fail "$dir/run.json is not complete"
# the record was made with sensor_gain=1.12 and sensor_offset.fz=3: the diagnosis must name both
python3 - "$dir/diagnose/diagnosis.json" <<'PY' || fail "the diagnosis did not name the hidden gain and offset"
import json, sys
d = json.load(open(sys.argv[1]))
named = json.dumps(d["effects"])
missing = [e for e in ("sensor_gain", "sensor_offset") if e not in named]
print("diagnosis:", d["verdict"], "effects", [e.get("effect") for e in d["effects"]], "missing", missing)
sys.exit(1 if missing else 0)
PY
echo "demo check: $dir holds the $mode demo"
