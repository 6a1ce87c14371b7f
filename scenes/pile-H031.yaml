# The paper's higher pile, H = 0.31 m (experiments #5-#9 of Table I), full-size soil
# (the paper's had 17 176 particles).
extends: base.yaml
pile:
  height_m: 0.31
