# The paper's lower pile, H = 0.23 m (experiments #1-#4 of Table I), full-size soil
# (10-20 mm, D50 14 mm; the paper's had 15 144 particles). Every series scene on this
# pile reuses its cached checkpoint.
extends: base.yaml
pile:
  height_m: 0.23
render:
  camera: dig_window         # the pile and the bucket's path, fixed: the paper's Figure 10 framing
  snapshot_times_s: [0, 4.4, 8.8, 13.2, 17.6, 22]   # s since first contact: Figure 10's six panels
