# The paper's lower pile, H = 0.23 m (experiments #1-#4 of Table I), full-size soil
# (10-20 mm, D50 14 mm; the paper's had 15 144 particles). Every series scene on this
# pile reuses its cached checkpoint.
extends: base.yaml
# The paper calibrated its particle friction until the pile stood at 31 deg. Here no
# grain-scale parameter moves the slope a dam break leaves (docs/validation.md, section 1:
# the deposit of a collapse, 26-28 deg whatever phi), so the face is formed: the box's
# contents are cut at 32 deg from the gate's foot before the gate goes, and the face stands
# at 31.5 +- 0.5 deg (the slope study's slice, five seeds; calibrated on the slope alone).
# The box is lengthened by half the face's run at 31 deg (0.19 m of 0.38), so that the
# pile holds what the paper's 0.40 m box held filled to H, the grains it let flow out.
pile_box:
  length_m: 0.59             # m: 0.40 + 0.19 (start_x_m, the back plate, stays at 0.40)
pile:
  height_m: 0.23
  cut_slope_deg: 32          # deg, calibrated on the slope: the face stands at 31 deg
render:
  camera: dig_window         # the pile and the bucket's path, fixed: the paper's Figure 10 framing
  snapshot_times_s: [0, 4.4, 8.8, 13.2, 17.6, 22]   # s since first contact: Figure 10's six panels
