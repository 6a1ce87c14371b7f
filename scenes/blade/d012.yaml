# The flat blade pushed at 0.05 m/s through the level bed of bed.yaml at a cutting depth of
# 0.12 m (docs/validation.md, section 6; scripts/blade-forces.py compares its forces.csv with
# the fundamental earthmoving equation).
extends: bed.yaml
trajectory:
  kind: csv
  file: push-d012.csv
