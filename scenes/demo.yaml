# The demo: the paper's experiment #2 (H = 0.23 m, h = 0.08 m) with every particle
# twice the paper's size (20-40 mm, about 2 000 particles) so that it runs in minutes on
# two cores. (At h = 0.04 m the bucket's floor would skim the 20-40 mm grains that rolled
# out onto the bin's floor and squeeze them into it.) README: scripts/demo.sh runs it.
# Not a reproduction of the paper's figures: scenes/series/ holds those.
extends: base.yaml

time_step_s: 3.0e-4          # s, 86 % of the critical step of the 20 mm particles (88 % of the stable one)
soil:
  size_scale: 2              # 20-40 mm instead of 10-20 mm
trajectory:
  start:
    z_m: 0.08                # m, h
  operator:
    # N: grains twice the paper's jam the bucket sooner; at 200 N it stops after 12 cm
    # with nothing inside (measured), at 600 N it pushes 0.21 m and lifts 2 kg
    force_limit_N: 600
dig:
  duration_s: 12             # s
output:
  snapshot_interval_s: 0.5   # s
render:
  camera: dig_window         # the pile and the bucket's path, fixed (docs/rendering.md)
  snapshot_times_s: [0, 2, 4, 6, 8, 10]   # s since first contact: the demo's Figure 10
  video_fps: 20
