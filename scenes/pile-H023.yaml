# The paper's lower pile, H = 0.23 m (experiments #1-#4 of Table I), full-size soil
# (10-20 mm, D50 14 mm; the paper's had 15 144 particles). Every series scene on this
# pile reuses its cached checkpoint.
extends: base.yaml
# The paper calibrated its particle friction until the pile stood at 31 deg. Here no
# grain-scale parameter moves the slope a dam break leaves (docs/validation.md, section 1:
# the deposit of a collapse, 25-26 deg whatever phi), so the face is formed: the box's
# contents are cut at 35 deg from the gate's foot before the gate goes, and the face
# subsides with the loose fill to 31.6 +- 0.2 deg (the slope study's slice, five seeds;
# calibrated on the slope alone, not yet checked at full size). The box is filled to 1.3 H,
# so that the subsided top still reaches H and is trimmed there, and lengthened by the
# face's run (the cut plane meets the fill's top 0.38 m behind the gate), so that the flat
# top behind the crest is the paper's 0.40 m box.
pile_box:
  length_m: 0.78             # m: 0.40 + 0.38 (start_x_m, the back plate, stays at 0.40)
pile:
  height_m: 0.23
  fill_margin: 1.3
  cut_slope_deg: 35         # deg, calibrated: the face subsides to 31 deg
render:
  camera: dig_window         # the pile and the bucket's path, fixed: the paper's Figure 10 framing
  snapshot_times_s: [0, 4.4, 8.8, 13.2, 17.6, 22]   # s since first contact: Figure 10's six panels
