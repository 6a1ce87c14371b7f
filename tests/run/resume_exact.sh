#!/usr/bin/env bash
# Resume is exact for one scene kind of the small dig (3 s of it): csv (the CSV trajectory),
# operator (the operator model, with a switch to rotate-and-lift), render (the renderer on:
# PNG snapshots, montage, video) or half (the half domain). The run is killed with SIGKILL
# right after a checkpoint at 20, 50 and 90 % of its dig (the test hook
# BUCKETDEM_KILL_AT_DIG_TIME_S, docs/run-output.md: just after first contact, midway, after
# the last snapshot), besides its wall-clock checkpoints, and resumed on the other thread
# count (1 and 2); every file the resumed run leaves must be the uninterrupted run's
# (1 thread) byte for byte, dig.mp4 included (its frames counted by decoding it too),
# run.json field by field but for its wall-clock figures and thread count
# (compare_run_json.py).
# The pile comes from CACHE (the fixture run.resume_exact_pile); the half domain makes its
# own pile in WORK.
# Usage: resume_exact.sh KIND BUCKETDEM SCENE CACHE WORK VIDEO_FRAMES
# (VIDEO_FRAMES: tests/run/video_frames, which prints the frames a video decodes to)
set -euo pipefail
kind=$1 bin=$2 scene=$3 cache=$4 work=$5 video_frames=$6
here=$(cd "$(dirname "$0")" && pwd)
case $kind in
  csv) extra=() ;;
  # a quicker push against a lower limit than the scene's, so that the switch comes in the 3 s
  operator) extra=(--set trajectory.kind=operator --set trajectory.operator.push_speed_m_s=0.1
                   --set trajectory.operator.force_limit_N=60) ;;
  render) extra=(--set render.enabled=true --set render.width_px=96 --set render.height_px=64
                 --set render.msaa_samples=1 --set render.shadows=false --set render.video_fps=10
                 --set 'render.snapshot_times_s=[0, 0.5, 1, 2]') ;;
  half) extra=(--set pile.half_domain=true) cache=$work/cache ;;
  *) echo "unknown kind $kind"; exit 2 ;;
esac
args=(--quiet --cache "$cache" --set dig.duration_s=3 --set output.checkpoint_interval_s=0.3
      --set output.snapshot_interval_s=1 "${extra[@]}")
rm -rf "$work"
mkdir -p "$work"
# the pile first, so that every run below reads it from the cache (pile.json says so)
"$bin" run "$scene" --pile-only --out "$work/pile" "${args[@]}" > /dev/null
"$bin" run "$scene" --out "$work/whole" --threads 1 "${args[@]}" > /dev/null
if [ "$kind" = operator ]; then
  python3 -c 'import json, sys; assert json.load(open(sys.argv[1]))["operator_switches"]' "$work/whole/run.json" ||
    { echo "the operator did not switch within the dig: the test would not cover its restored switches"; exit 1; }
fi
if [ "$kind" = render ]; then
  [ -s "$work/whole/dig.mp4" ] && [ "$(ls "$work/whole/images" | wc -l)" -ge 5 ] ||
    { echo "the uninterrupted run rendered too little: $(ls "$work/whole" "$work/whole/images")"; exit 1; }
fi

decoded_frames() { "$video_frames" "$1"; }
if [ "$kind" = render ]; then
  whole_frames=$(decoded_frames "$work/whole/dig.mp4")
  [ "$whole_frames" -gt 20 ] || { echo "the uninterrupted run's video has $whole_frames frames"; exit 1; }
fi

# every file of the uninterrupted run ($1) in the resumed one ($2), and no other
same_outputs() {
  local whole=$1 dir=$2 f
  diff <(cd "$whole" && find . -type f | sort) <(cd "$dir" && find . -type f | sort) ||
    { echo "$dir: other files than the uninterrupted run's"; return 1; }
  while read -r f; do
    [ "$f" = ./run.json ] && continue
    cmp "$whole/$f" "$dir/$f" || { echo "$dir: $f differs from the uninterrupted run's"; return 1; }
  done < <(cd "$whole" && find . -type f)
  if [ "$kind" = render ]; then
    local frames
    frames=$(decoded_frames "$dir/dig.mp4")
    [ "$frames" = "$whole_frames" ] || { echo "$dir: dig.mp4 decodes to $frames frames, not $whole_frames"; return 1; }
  fi
  python3 "$here/compare_run_json.py" "$whole/run.json" "$dir/run.json"
}

threads_killed=(2 1 2 1)
threads_resumed=(1 2 1 2)
# at 20, 50 and 90 % of the uninterrupted dig (0.6, 1.5 and 2.7 s of 3 s); with the renderer
# also one step before the PNG of 0.5 s after first contact is due (a resumed renderer once
# skipped the snapshots due at its first step, taking them for ones drawn before the kill)
kill_times=$(python3 -c 'import json, sys
run = json.load(open(sys.argv[1]))
dig_s = run["dig_time_s"]
times = [f"{f * dig_s:.3f}" for f in (0.2, 0.5, 0.9)]
if sys.argv[2] == "render":
    times.append(repr(run["first_contact_time_s"] + 0.5 - run["dt_s"] * (1 - 1e-6)))
print(" ".join(times))' "$work/whole/run.json" "$kind")
k=0
for kill_s in $kill_times; do
  dir=$work/killed-$kill_s
  rc=0
  BUCKETDEM_KILL_AT_DIG_TIME_S=$kill_s "$bin" run "$scene" --out "$dir" --threads "${threads_killed[k]}" "${args[@]}" \
    > /dev/null 2>&1 || rc=$?
  [ "$rc" -eq 137 ] || { echo "the run to be killed at $kill_s s ended with exit $rc, not SIGKILL (137)"; exit 1; }
  python3 - "$dir/run.json" "$kill_s" <<'EOF'
import json, sys
run = json.load(open(sys.argv[1]))
assert not run["complete"], "the killed run says it is complete"
assert run["dig_time_s"] + 1e-9 >= float(sys.argv[2]), f"killed at dig time {run['dig_time_s']}, before {sys.argv[2]} s"
EOF
  [ -f "$dir/checkpoint.bin" ] || { echo "no checkpoint after the kill at $kill_s s"; exit 1; }
  if [ "$kind" = render ]; then
    # the killed run's video is in closed segments, each playable, and the open one's frames
    [ ! -e "$dir/dig.mp4" ] || { echo "the killed run left a dig.mp4"; exit 1; }
    for segment in "$dir"/.video/dig-[0-9][0-9][0-9][0-9].mp4; do
      [ -e "$segment" ] || continue
      [ "$(decoded_frames "$segment")" = 10 ] || { echo "$segment: not a closed segment of 10 frames"; exit 1; }
    done
  fi
  "$bin" run --resume "$dir" --cache "$cache" --threads "${threads_resumed[k]}" 2> "$dir.log" > /dev/null
  grep -q "resuming from .* at dig time" "$dir.log" ||
    { echo "the run did not resume from its checkpoint:"; cat "$dir.log"; exit 1; }
  same_outputs "$work/whole" "$dir"
  echo "$kind: killed at $kill_s s on ${threads_killed[k]} thread(s), resumed on ${threads_resumed[k]}:" \
    "the uninterrupted run's files"
  k=$((k + 1))
done
