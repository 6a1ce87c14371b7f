# The small dig of the analysis tests (issue 4): a low pile (H = 0.15 m) of grains three
# times the paper's size (30-60 mm, about 170 of them) and a quick programmed path, so
# that a pile takes seconds and a dig a few seconds of simulation. `bucketdem synthesize` and
# `bucketdem diagnose` run on it in minutes; it is for testing the analysis, not for
# reproducing the paper (scenes/series/ does that).
extends: base.yaml

time_step_fraction: 0.7      # of the critical step of the smallest grains (4.5e-4 s for 30 mm), so
                             # that particle_size probes with smaller grains get a stable step too
soil:
  size_scale: 3              # 30-60 mm instead of 10-20 mm
pile:
  height_m: 0.15             # m, H
  # the slope is cut at 25 deg (just under the 25.5 deg this soil's reduced pile flows to)
  # before the gate goes: the paper's free flow, with grains a third of H, leaves heaps of
  # 7 to 21 deg for seeds 1-5 (measured), a different pile for every seed; the cut piles
  # hold 164-198 grains (seeds 1-6)
  cut_slope_deg: 25          # deg
# beta_d = 0.3 (restitution ~0.37) instead of Table II's 0.02 (~0.94): with 0.02 these
# coarse grains bounce and roll out of a 0.15 m pile and leave a 6 deg heap and a floor
# strewn with grains (measured); with 0.3 the heap stands at 24 deg
contact:
  particle_particle: {damping_ratio: 0.3}
  particle_plate: {damping_ratio: 0.3}
  particle_bucket: {damping_ratio: 0.3}
trajectory:
  # a programmed path (the operator model's on the pile of seed 1, with 0.5 s of approach;
  # scripts/make_small_dig_trajectory.sh): every run of the scene, whatever its pile or
  # physics, follows the same poses
  kind: csv
  file: small-dig-trajectory.csv
dig:
  duration_s: 6.0            # s (the path ends at 4.9 s, the run 0.5 s later)
  hold_s: 0.5                # s
output:
  snapshot_interval_s: 2.0   # s
render:
  enabled: false             # the analysis needs forces, not pictures (the demo turns it on)
  snapshot_times_s: [0, 1, 2, 3]   # s since first contact: the snapshots and the plot's time axis
  video_fps: 20
