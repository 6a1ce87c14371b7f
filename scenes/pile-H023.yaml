# The paper's lower pile, H = 0.23 m (experiments #1-#4 of Table I), full-size soil
# (10-20 mm, D50 14 mm; the paper's had 15 144 particles). Every series scene on this
# pile reuses its cached checkpoint.
extends: base.yaml
pile:
  height_m: 0.23
