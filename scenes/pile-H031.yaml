# The paper's higher pile, H = 0.31 m (experiments #5-#9 of Table I), full-size soil
# (the paper's had 17 176 particles).
extends: base.yaml
pile:
  height_m: 0.31
render:
  camera: dig_window         # the pile and the bucket's path, fixed: the paper's Figure 10 framing
  snapshot_times_s: [0, 4.4, 8.8, 13.2, 17.6, 22]   # s since first contact: Figure 10's six panels
