# phi of the simulated gravel (docs/shear-test.md; docs/validation.md, section 6): a split box
# 0.20 m x 0.10 m of the paper's grains (base.yaml), struck off at 0.14 m; the lower half
# (0.05 m) moves 0.03 m at 0.02 m/s under the upper half (frictionless walls). Normal stress:
# the weight of the 0.09 m of grains above the plane. `--set shear.height_m=0.20` doubles it.
extends: ../base.yaml
shear:
  kind: box
  length_m: 0.20             # m, ten of the largest grains
  width_m: 0.10              # m, between frictionless side plates (the blade's slice)
  height_m: 0.14             # m
  plane_height_m: 0.05       # m, the shear plane above the tray floor
  speed_m_s: 0.02            # m/s
  displacement_m: 0.03       # m
