# Series 9 (H = 0.31 m, h = 0.23 m) with grains of D50 9 mm instead of 14 mm, on the half
# domain (the paper ran this one on the full domain, 97 126 grains; docs/validation.md,
# section 5): the grain-size trend of the negative vertical force during penetration. Its own
# pile (cached); the first 5 s.
extends: ../series/series-9.yaml
soil:
  size_scale: 0.6429         # 9 / 14: 6.4-12.9 mm
time_step_fraction: 0.8      # of the smallest grains' critical step: base.yaml's 1.0e-4 s is 0.81 of the 10 mm grains'
pile:
  half_domain: true          # y > 0 only, a frictionless plate at y = 0 (forces doubled)
dig:
  duration_s: 5              # s: the negative vertical force peaks in the first seconds
render:
  snapshot_times_s: [0, 1, 2, 3, 4]   # s since first contact
