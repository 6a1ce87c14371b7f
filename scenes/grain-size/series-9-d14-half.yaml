# Series 9 (H = 0.31 m, h = 0.23 m) with the paper's grains (D50 14 mm) on the half domain:
# beside series 9 itself (full domain) it separates the domain's share of the grain-size trend
# from the grains' (docs/validation.md, section 5). Its own pile (cached); the first 5 s.
extends: ../series/series-9.yaml
pile:
  half_domain: true          # y > 0 only, a frictionless plate at y = 0 (forces doubled)
dig:
  duration_s: 5              # s: the negative vertical force peaks in the first seconds
render:
  snapshot_times_s: [0, 1, 2, 3, 4]   # s since first contact
