# delta of the simulated gravel on the bucket material (docs/shear-test.md; docs/validation.md,
# section 6): a box 0.20 m x 0.10 m (frictionless walls 2 mm above the plate) of the paper's
# grains (base.yaml), struck off at 0.08 m, on a plate of the bucket material
# (contact.particle_bucket) sliding 0.06 m at 0.02 m/s beneath them (over 0.03 m the ratio
# was still rising). Normal stress: the weight of every grain. `--set shear.height_m=0.16`
# doubles it.
extends: ../base.yaml
shear:
  kind: plate
  length_m: 0.20             # m
  width_m: 0.10              # m
  height_m: 0.08             # m
  speed_m_s: 0.02            # m/s
  displacement_m: 0.06       # m
